#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.h"
#include "lidar_slam/io/recording_info.h"

namespace lidar_slam::cli {
namespace {

// Nanoseconds of bag time as "12.345 s".
std::string seconds(std::int64_t ns) {
  char text[48];
  std::snprintf(text, sizeof text, "%.3f s", static_cast<double>(ns) * 1e-9);
  return text;
}

void print_info(const RecordingInfo& info) {
  std::cout << info.path << ": " << info.format << "\n";
  std::int64_t first = 0, last = 0;
  for (const BagTopic& t : info.topics) {
    std::cout << "  topic " << t.name << "  " << t.type << "  " << t.messages << " messages";
    if (t.messages > 0) {
      std::cout << " over " << seconds(t.last_ns - t.first_ns);
      first = first == 0 ? t.first_ns : std::min(first, t.first_ns);
      last = std::max(last, t.last_ns);
    }
    std::cout << "\n";
  }
  if (last > 0)
    std::cout << "  duration " << seconds(last - first) << " (bag time, first to last message)\n";
  if (!info.bag_note.empty()) std::cout << "  note: " << info.bag_note << "\n";
  if (!info.sensor.empty()) {
    char span[96];
    std::snprintf(span, sizeof span, "%.3f s", info.last_stamp - info.first_stamp);
    std::cout << "  sensor " << info.sensor << "\n  " << info.data_packets << " data packets, "
              << info.frames << " sweeps over " << span << " (first to last sweep start)\n"
              << "  times: " << info.time_source << "\n";
  }
  if (!info.rate_note.empty()) std::cout << "  note: " << info.rate_note << "\n";
  if (!info.skipped.empty()) std::cout << "  also: " << info.skipped << "\n";
  if (info.format == "Velodyne pcap") {
    std::cout << "  GPS: " << info.gps_fixes << " fixes, " << info.gps_fixes_during_sweeps
              << " of them during the sweeps";
    if (!info.gps_note.empty()) std::cout << " (" << info.gps_note << ")";
    std::cout << "\n";
  }
  for (const std::string& c : info.commands) std::cout << "  run: " << c << "\n";
}

}  // namespace

Action add_info_command(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "info", "what a recording holds (topics, sensor, sweeps, GPS) and how to run on it");
  sub->add_option("file", *path, "a Velodyne .pcap or a ROS 2 bag (.db3, .mcap or its folder)")
      ->required()
      ->check(CLI::ExistingPath);
  return [path] {
    print_info(inspect_recording(*path));
    return 0;
  };
}

}  // namespace lidar_slam::cli
