#pragma once
// The options that pick a bag's frames, shared by run, compare and ground: --topic, --stamp.
#include <CLI/CLI.hpp>
#include <string>

#include "lidar_slam/io/recording_frames.h"

namespace lidar_slam::cli {

/// Adds --topic (into `topic`) and --stamp header|bag (into `stamp`) to `sub`.
void add_recording_options(CLI::App* sub, std::string& topic, FrameStamp& stamp);

}  // namespace lidar_slam::cli
