#pragma once
// `lidar_slam study`: every cell of a manifest on this machine, in worker processes, then the
// aggregate. A cell is done when its cell.json matches the digests of what it was run from
// (the cell's settings and command, its config bytes, its input files' names, sizes and
// times, the lidar_slam binary) and its run.json says complete; done cells are not run again,
// so a study cut short by Ctrl-C resumes where it stopped.
#include <cstddef>
#include <string>
#include <vector>

#include "lidar_slam/app/study_manifest.h"

namespace lidar_slam {

struct StudyOptions {
  std::string out_dir;   ///< results: OUT/sim, OUT/cells/<id>, OUT/plan.json, OUT/aggregate
  std::size_t jobs = 0;  ///< worker processes; 0 = the machine's cores
  std::string binary;    ///< the lidar_slam the cells run; empty = this program
};

struct StudyOutcome {
  std::size_t cells = 0;            ///< cells in the plan
  std::size_t reused = 0;           ///< done before and unchanged, not run again
  std::size_t ran = 0;              ///< run and finished now
  std::vector<std::string> failed;  ///< "<id>: exit N (see <log>)"
  bool interrupted = false;         ///< a stop signal cut the study short; no aggregate
  std::string summary;              ///< lines for the terminal
};

StudyOutcome run_study(const StudyManifest& manifest, const StudyOptions& options);

}  // namespace lidar_slam
