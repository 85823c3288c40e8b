#include "lidar_slam/config/yaml_text.h"

#include <charconv>
#include <fstream>
#include <sstream>

#include "lidar_slam/common/error.h"

namespace lidar_slam::yaml {

std::string read_file_text(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::in | std::ios::binary);
  if (!in) throw_input_error(path, -1, "cannot open " + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

YAML::Node parse_document(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw_input_error(name, e.mark.line + 1, "YAML syntax error: " + e.msg);
  }
}

std::string number_text(double value) {
  char buffer[64];
  auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  std::string text(buffer, ptr);
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace lidar_slam::yaml
