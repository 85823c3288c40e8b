#include "lidar_slam/common/atomic_file.h"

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

}  // namespace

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
