// Which reader a bag goes to, and what the readers share.
#include "lidar_slam/io/bag_reader.h"

#include <yaml-cpp/yaml.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/mcap_bag.h"
#include "lidar_slam/io/ros2_bag.h"
#include "point_cloud_io_detail.h"

namespace lidar_slam {

std::string list_topics(const std::vector<BagTopic>& topics) {
  if (topics.empty()) return "no topics";
  std::string out;
  for (const BagTopic& t : topics) {
    if (!out.empty()) out += ", ";
    out += t.name + " (" + t.type + ", " + std::to_string(t.messages) + " messages)";
  }
  return out;
}

const std::string& BagReader::note() const {
  static const std::string none;
  return none;
}

namespace {

// rosbag2 names its files .mcap and .db3, but a renamed file is still read by its magic.
bool starts_as_mcap(const std::string& path) {
  char head[8] = {0};
  std::ifstream in(path, std::ios::binary);
  in.read(head, sizeof head);
  return in.gcount() == sizeof head && std::memcmp(head, "\x89MCAP0\r\n", sizeof head) == 0;
}

}  // namespace

const BagTopic& BagReader::find_topic(const std::string& name, const std::string& type) const {
  const BagTopic* found = nullptr;
  std::size_t of_type = 0;
  for (const BagTopic& t : topics()) {
    if (!name.empty() && t.name == name) return t;
    if (name.empty() && t.type == type) {
      found = &t;
      ++of_type;
    }
  }
  if (name.empty() && of_type == 1) return *found;
  const std::string wanted = name.empty() ? "no single topic of type " + type : "no topic " + name;
  throw_input_error(path(), -1, wanted + "; the bag holds: " + list_topics(topics()));
}

BagFile bag_file_of(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(path, ec)) {
    const bool mcap = detail::lower_extension(path) == ".mcap" || starts_as_mcap(path);
    return {path, mcap ? "mcap" : "sqlite3"};
  }
  const fs::path meta = fs::path(path) / "metadata.yaml";
  if (!fs::is_regular_file(meta, ec)) {
    throw_input_error(path, -1, "folder without metadata.yaml: not a ROS 2 bag");
  }
  try {
    const YAML::Node info = YAML::LoadFile(meta.string())["rosbag2_bagfile_information"];
    const std::string storage = info["storage_identifier"].as<std::string>("");
    if (storage != "sqlite3" && storage != "mcap") {
      throw_input_error(meta.string(), -1, "storage '" + storage + "' is not sqlite3 or mcap");
    }
    const YAML::Node files = info["relative_file_paths"];
    if (!files || files.size() != 1) {
      throw_input_error(meta.string(), -1, "a bag split over several files is not read yet");
    }
    return {(fs::path(path) / files[0].as<std::string>()).string(), storage};
  } catch (const YAML::Exception& e) {
    throw_input_error(meta.string(), e.mark.line + 1, std::string("not valid YAML: ") + e.what());
  }
}

std::unique_ptr<BagReader> open_bag(const std::string& path) {
  const BagFile file = bag_file_of(path);
  if (file.storage == "mcap") return std::make_unique<McapBag>(file.path);
  return std::make_unique<Ros2Db3>(file.path);
}

}  // namespace lidar_slam
