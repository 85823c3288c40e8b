#pragma once
// Results files are written under a temporary name and renamed when whole, so a reader never
// sees a half-written file under its final name. Every writer of a results folder goes through
// here, so a failed write (full disk, I/O error, quota) never leaves its temporary file behind.
// Whole results folders get the same treatment from StagedFolder: written beside their final
// place and swapped in when complete, so an earlier result is never lost to a failed one.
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

/// What becomes of a staged folder that was neither committed nor kept (the job threw).
enum class UnfinishedFolder {
  kDiscard,    ///< removed: the folder holds nothing that says it is incomplete
  kKeepIfNew,  ///< moved in when there was no earlier result (its run.json says incomplete),
               ///< else removed
};

/// A results folder written into a sibling FINAL.new-PID and swapped into FINAL by commit():
/// the old FINAL is renamed aside, the new one renamed in, then the old removed, so FINAL is
/// at every moment either the old result or the new one, whole.
class StagedFolder {
 public:
  /// Usage Error when `final_dir` is a file, or a non-empty folder without `force`, or a
  /// non-empty folder without `marker` in it (not an earlier output of this command, so
  /// --force does not delete it). Input Error when the staging folder cannot be created.
  StagedFolder(const std::string& final_dir, bool force, const std::string& marker,
               UnfinishedFolder unfinished);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  /// Where the job writes its files until commit().
  const std::string& dir() const { return staging_; }
  /// Swaps the staging folder into the final place; input Error naming it on failure (the old
  /// folder is then back in place).
  void commit();
  /// For a job that stopped early with files marked incomplete: they move to the final place
  /// when nothing was there before; an earlier result is kept and they stay in dir().
  /// Returns where they are.
  std::string keep_partial();

 private:
  std::string final_;
  std::string staging_;
  bool had_old_ = false;  ///< the final folder held files when the job started
  bool settled_ = false;
  UnfinishedFolder unfinished_;
};

}  // namespace lidar_slam
