#include "lidar_slam/common/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

void remove_quietly(const std::string& path) {
  std::error_code ignored;  // the original failure is the one worth reporting
  fs::remove(path, ignored);
}

/// FINAL without a trailing slash, so that its siblings are FINAL.new-PID and FINAL.old-PID.
fs::path folder_name(const std::string& dir) {
  fs::path p = fs::path(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p;
}

std::string sibling(const fs::path& dir, const char* what) {
  return dir.string() + "." + what + "-" + std::to_string(getpid());
}

/// True when dir holds files; usage Error when it is not a folder.
bool check_existing(const fs::path& dir, bool force, const std::string& marker) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return false;
  if (!fs::is_directory(dir, ec)) {
    throw_usage_error("--out " + dir.string() + " exists and is not a folder");
  }
  if (fs::is_empty(dir, ec)) return false;
  if (!force) {
    throw_usage_error("--out " + dir.string() +
                      " is not empty (an earlier result?); use --force to replace it");
  }
  if (!fs::exists(dir / marker, ec)) {
    throw_usage_error("--out " + dir.string() + " is not empty and holds no " + marker +
                      " (not an earlier result of this command); refusing to replace it");
  }
  return true;
}

}  // namespace

StagedFolder::StagedFolder(const std::string& final_dir, bool force, const std::string& marker,
                           UnfinishedFolder unfinished)
    : unfinished_(unfinished) {
  const fs::path final_path = folder_name(final_dir);
  final_ = final_path.string();
  had_old_ = check_existing(final_path, force, marker);
  staging_ = sibling(final_path, "new");
  std::error_code ec;
  fs::remove_all(staging_, ec);  // left by an earlier process of the same id
  fs::create_directories(staging_, ec);
  if (ec) {
    throw Error(ErrorKind::kInput, "cannot create the results folder " + final_ + " (in " +
                                       staging_ + "): " + ec.message());
  }
}

// The job threw. Its partial files move in only where they replace nothing; beside an
// earlier result they would only take space.
StagedFolder::~StagedFolder() {
  if (settled_) return;
  if (unfinished_ == UnfinishedFolder::kKeepIfNew && !had_old_) {
    try {
      commit();
      return;
    } catch (const Error&) {
      // The job's own error is the one being reported; the staging folder goes.
    }
  }
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void StagedFolder::commit() {
  std::error_code ec;
  const std::string old = sibling(fs::path(final_), "old");
  const bool old_there = fs::exists(final_, ec);
  if (old_there) {
    fs::remove_all(old, ec);
    fs::rename(final_, old, ec);
    if (ec) throw_input_error(final_, -1, "cannot move the earlier result aside: " + ec.message());
  }
  fs::rename(staging_, final_, ec);
  if (ec) {
    std::error_code ignored;
    if (old_there) fs::rename(old, final_, ignored);
    throw_input_error(
        final_, -1,
        "cannot move the new result in place (it is in " + staging_ + "): " + ec.message());
  }
  settled_ = true;
  if (old_there) {
    fs::remove_all(old, ec);
    if (ec) throw_input_error(old, -1, "cannot remove the earlier result: " + ec.message());
  }
}

std::string StagedFolder::keep_partial() {
  if (had_old_) {
    settled_ = true;
    return staging_;
  }
  commit();
  return final_;
}

std::string partial_path(const std::string& path) { return path + ".part"; }

void write_file_atomically(const std::string& path,
                           const std::function<void(const std::string& partial)>& write) {
  const std::string partial = partial_path(path);
  try {
    write(partial);
  } catch (...) {
    remove_quietly(partial);
    throw;
  }
  std::error_code ec;
  fs::rename(partial, path, ec);
  if (ec) {
    remove_quietly(partial);
    throw_input_error(path, -1, "cannot write: " + ec.message());
  }
}

void write_text_atomically(const std::string& path, const std::string& text) {
  write_file_atomically(path, [&](const std::string& partial) {
    errno = 0;
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();  // flushes: a full disk shows here at the latest
    if (!out) {
      const std::string why = errno != 0 ? std::strerror(errno) : "I/O error";
      throw_input_error(path, -1, "cannot write: " + why);
    }
  });
}

}  // namespace lidar_slam
