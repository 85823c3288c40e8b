#pragma once
// `study.yaml`: many sequences x parameter-grid points x ground methods. The manifest is read
// once, here, and expanded into cells, each one `lidar_slam run` then `lidar_slam eval` with a
// fully resolved config; `study`, `study-plan` (which the Snakefile reads) and
// `study-aggregate` all take their cells from plan_study, so they can never disagree.
#include <string>
#include <utility>
#include <vector>

namespace lidar_slam {

/// Where a sequence's reference comes from (exactly one of gps and gt_poses).
struct StudyReference {
  std::string gps;       ///< GPS log: OXTS folder, NMEA or CSV file
  std::string gt_poses;  ///< or ground-truth poses (TUM, or KITTI with gt_times)
  std::string gt_times;  ///< times of a KITTI ground-truth file
  std::string kind;      ///< OXTS: ins | gps (sets eval.reference); empty keeps the config's
};

template <class V>
void visit(V& v, StudyReference& r) {
  v.field("gps", r.gps, "GPS log: OXTS folder, NMEA or CSV file");
  v.field("gt_poses", r.gt_poses, "ground-truth poses (TUM/KITTI)");
  v.field("gt_times", r.gt_times, "times of a KITTI ground-truth file");
  v.choice("kind", r.kind, "ins | gps", {"ins", "gps"});
}

/// One sequence of the manifest. Relative paths are taken from the manifest's folder, except
/// the reference of a simulated sequence, which is taken inside the simulated folder.
struct StudySequence {
  std::string name;      ///< folder and table name: letters, digits, '_', '-', '.'
  std::string input;     ///< sequence folder (empty when simulated)
  std::string simulate;  ///< scenario YAML simulated into OUT/sim/<name> first
  std::string config;    ///< config YAML of every cell of this sequence
  std::string frames;    ///< "A:B" (B exclusive), "A:" or ":B"; empty for all
  StudyReference reference;
  int line = -1;  ///< manifest line of the entry, for error messages
};

template <class V>
void visit(V& v, StudySequence& s) {
  v.field("name", s.name, "folder and table name");
  v.field("input", s.input, "sequence folder");
  v.field("simulate", s.simulate, "scenario YAML simulated first (then input is left out)");
  v.field("config", s.config, "config YAML");
  v.field("frames", s.frames, "A:B, frames A to B-1");
  v.section("reference", s.reference, "gps or gt_poses (+ gt_times), kind");
}

/// One override of a grid point: the config key by its dotted path and the YAML value.
struct GridSetting {
  std::string key;    ///< e.g. mapping.keyframe_distance
  std::string value;  ///< the scalar as written in the manifest
};

struct StudyManifest {
  std::string file;  ///< the manifest's path as given
  std::vector<StudySequence> sequences;
  std::vector<std::string> methods{"lego", "refined", "gpf"};
  /// Keys in manifest order, each with its values; the grid is their Cartesian product.
  std::vector<std::pair<std::string, std::vector<std::string>>> grid;
};

/// Reads and checks a manifest: unknown keys, a missing config, a bad method or grid key are
/// input errors naming the key, the file and the line.
StudyManifest load_study_manifest(const std::string& path);

/// A simulation to run before the cells that read it.
struct StudySimulation {
  std::string name;               ///< the sequence's name
  std::string scenario;           ///< scenario YAML (resolved path)
  std::string out_dir;            ///< OUT/sim/<name>
  std::vector<std::string> args;  ///< lidar_slam arguments (after the program name)
};

/// One cell: a sequence at one grid point with one method.
struct StudyCell {
  std::string id;        ///< <sequence>/<point>/<method>, also its folder under OUT/cells
  std::string sequence;  ///< sequence name
  std::string point;     ///< grid point label ("base" without a grid)
  std::string method;    ///< ground method
  std::vector<GridSetting> settings;         ///< the grid point's overrides
  std::string dir;                           ///< OUT/cells/<id>
  std::string config_path;                   ///< dir/config.yaml, the resolved config the run reads
  std::string config_text;                   ///< its bytes
  std::string input;                         ///< sequence folder (resolved)
  StudyReference reference;                  ///< gps or gt_poses (+ gt_times), resolved paths
  std::vector<std::string> reference_files;  ///< those paths, for the inputs' digest
  std::string simulation;              ///< the StudySimulation's name this cell waits for, or empty
  std::vector<std::string> run_args;   ///< `lidar_slam run ...` (after the program name)
  std::vector<std::string> eval_args;  ///< `lidar_slam eval ...`
};

struct StudyPlan {
  std::vector<StudySimulation> simulations;
  std::vector<StudyCell> cells;  ///< sequences, then grid points, then methods, manifest order
};

/// Expands the manifest for results under out_dir. Reads the base configs (not the inputs).
StudyPlan plan_study(const StudyManifest& manifest, const std::string& out_dir);

/// Writes each cell's config.yaml (only when its bytes differ, so file times stay put for
/// Snakemake) and OUT/plan.json.
void write_study_plan(const StudyPlan& plan, const std::string& out_dir);

/// plan.json's text: the simulations and cells with their argument lists.
std::string study_plan_json(const StudyPlan& plan);

}  // namespace lidar_slam
