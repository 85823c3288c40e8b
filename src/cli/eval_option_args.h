#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "lidar_slam/app/eval_job.h"
#include "lidar_slam/config/eval_options.h"

namespace lidar_slam::cli {

/// The scoring options `eval` and `compare` share. Each starts at the built-in eval option, so
/// that --help shows the real default; a config's eval section replaces it unless the option
/// is given on the command line.
struct EvalOptionArgs {
  std::string reference = EvalOptions{}.reference;     ///< OXTS: ins | gps
  std::string align = EvalOptions{}.align;             ///< alignment method name
  double first_metres = EvalOptions{}.first_metres;    ///< m of path fitted by first-metres
  std::string attitude;                                ///< "roll,pitch[,yaw]" in deg
  double clock_offset = EvalOptions{}.clock_offset_s;  ///< s added to trajectory times
  double max_gap = EvalOptions{}.max_gap_s;            ///< s between fixes a frame may fall in
  std::string export_reference;                        ///< TUM file to write; empty: none
  // The options as added, to tell a given value from a default.
  CLI::Option* reference_option = nullptr;
  CLI::Option* align_option = nullptr;
  CLI::Option* first_metres_option = nullptr;
  CLI::Option* attitude_option = nullptr;
  CLI::Option* clock_offset_option = nullptr;
  CLI::Option* max_gap_option = nullptr;

  /// --reference, --align, --first-metres, --start-attitude, --clock-offset, --max-gap,
  /// --export-reference.
  void add_to(CLI::App& sub);
  /// The options given on the command line, as overrides of the config's eval section.
  EvalOverrides given() const;
};

}  // namespace lidar_slam::cli
