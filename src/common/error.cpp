#include "lidar_slam/common/error.h"

namespace lidar_slam {

std::string format_error(const std::string& message, const Location& where) {
  if (where.file.empty()) return message;
  if (where.line >= 0) return where.file + ":" + std::to_string(where.line) + ": " + message;
  if (where.offset >= 0) {
    return where.file + " (byte " + std::to_string(where.offset) + "): " + message;
  }
  return where.file + ": " + message;
}

Error::Error(ErrorKind kind, const std::string& message, Location where)
    : std::runtime_error(format_error(message, where)),
      kind_(kind),
      where_(std::move(where)),
      message_(message) {}

void throw_input_error(const std::string& file, std::int64_t line, const std::string& message) {
  throw Error(ErrorKind::kInput, message, Location{file, line, -1});
}

void throw_input_error_at_offset(const std::string& file, std::int64_t offset,
                                 const std::string& message) {
  throw Error(ErrorKind::kInput, message, Location{file, -1, offset});
}

void throw_usage_error(const std::string& message) { throw Error(ErrorKind::kUsage, message); }

}  // namespace lidar_slam
