#pragma once
// The aggregate of a study: one drift table and its plots per sequence, the summary across
// sequences (mean, median and worst drift per method and grid point, how often each wins),
// and report.md. `study` calls it after its cells; `study-aggregate` (Snakemake's aggregate
// rule) calls it on cells run elsewhere. It reads each cell's trajectory and scores it with
// the cell's config against the sequence's reference (the same calls as `lidar_slam eval`),
// and nothing that depends on where or when the cells ran, so its files are byte-identical
// whoever ran the cells.
#include <string>

#include "lidar_slam/app/study_manifest.h"

namespace lidar_slam {

/// cells_dir: the study's results folder (holding cells/ and sim/). Writes into out_dir and
/// returns a few lines for the terminal. A cell without a complete run is an input error
/// naming it.
std::string aggregate_study(const StudyManifest& manifest, const std::string& cells_dir,
                            const std::string& out_dir);

}  // namespace lidar_slam
