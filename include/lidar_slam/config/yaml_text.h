#pragma once
// The text side of every YAML file the tool reads or writes (configs, scenarios, baselines,
// study manifests): reading the file, parsing it with syntax errors at their line, and the
// scalars the resolved dumps write.
#include <yaml-cpp/yaml.h>

#include <string>

namespace lidar_slam::yaml {

/// The whole file at `path`; an input Error "cannot open <what>" when it cannot be opened.
std::string read_file_text(const std::string& path, const std::string& what);

/// The YAML document in `text`; a syntax error is an input Error of `name` at its line.
YAML::Node parse_document(const std::string& text, const std::string& name);

/// The shortest text that reads back as `value`, with a '.', 'e' or 'n' in it so that a reader
/// sees a float ("1.0", not "1").
std::string number_text(double value);

/// `text` as a double-quoted YAML scalar (quotes and backslashes escaped).
std::string quoted(const std::string& text);

}  // namespace lidar_slam::yaml
