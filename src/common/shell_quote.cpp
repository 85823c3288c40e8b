#include "lidar_slam/common/shell_quote.h"

#include <cstring>

namespace lidar_slam {

std::string shell_quote(const std::string& word) {
  static const char* const kSafe =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_@%+=:,./-";
  bool safe = !word.empty();
  for (const char c : word) safe = safe && c != '\0' && std::strchr(kSafe, c) != nullptr;
  if (safe) return word;
  std::string out = "'";
  for (const char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string shell_command(const std::vector<std::string>& words) {
  std::string line;
  for (const std::string& w : words) line += (line.empty() ? "" : " ") + shell_quote(w);
  return line;
}

}  // namespace lidar_slam
