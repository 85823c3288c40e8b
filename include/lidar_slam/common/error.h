#pragma once
// One error type for the whole tool. Readers and loaders throw it with the file and the
// line (or byte offset) where the problem is; only cli/ turns it into a message and an
// exit code, so library code never prints or exits.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace lidar_slam {

enum class ErrorKind {
  kUsage,     // bad command line: exit 2
  kInput,     // bad or missing input file, bad config: exit 2
  kInternal,  // a bug or an impossible state: exit 1
};

/// Where in a file an error was found. line and offset are -1 when unknown.
struct Location {
  std::string file;
  std::int64_t line = -1;
  std::int64_t offset = -1;
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message, Location where = {});

  ErrorKind kind() const { return kind_; }
  const Location& where() const { return where_; }
  /// The bare message without the location prefix.
  const std::string& message() const { return message_; }

 private:
  ErrorKind kind_;
  Location where_;
  std::string message_;
};

/// "file:line: message", "file (byte N): message" or "file: message".
std::string format_error(const std::string& message, const Location& where);

/// Shorthands for the common cases.
[[noreturn]] void throw_input_error(const std::string& file, std::int64_t line,
                                    const std::string& message);
[[noreturn]] void throw_input_error_at_offset(const std::string& file, std::int64_t offset,
                                              const std::string& message);
[[noreturn]] void throw_usage_error(const std::string& message);

/// Process exit codes used by the CLI.
namespace exit_code {
constexpr int kOk = 0;
constexpr int kInternal = 1;
constexpr int kBadInput = 2;
constexpr int kRegression = 3;
constexpr int kDegraded = 4;  // --strict: a run degraded or lost (run.json status)
constexpr int kInterrupted = 130;
}  // namespace exit_code

}  // namespace lidar_slam
