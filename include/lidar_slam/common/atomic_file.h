#pragma once
// Results files are written under a temporary name and renamed when whole, so a reader never
// sees a half-written file under its final name. Every writer of a results folder goes through
// here, so a failed write (full disk, I/O error, quota) never leaves its temporary file behind.
#include <functional>
#include <string>

namespace lidar_slam {

/// The temporary name write_file_atomically writes to: path + ".part".
std::string partial_path(const std::string& path);

/// Calls write(partial_path(path)), then renames the result to path. When write throws or the
/// rename fails, the .part file is removed and the error propagates (a rename failure is an
/// input Error naming path); path itself is then untouched.
void write_file_atomically(const std::string& path,
                           const std::function<void(const std::string& partial)>& write);

/// write_file_atomically with the bytes of text; a failed open, write or close is an input
/// Error naming path.
void write_text_atomically(const std::string& path, const std::string& text);

}  // namespace lidar_slam
