#include "lidar_slam/app/study_manifest.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "lidar_slam/common/atomic_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/config/backend_preset.h"
#include "lidar_slam/config/config.h"
#include "lidar_slam/config/yaml_reader.h"
#include "lidar_slam/config/yaml_text.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
using yaml::line_of;

bool safe_name(const std::string& s, const std::string& extra) {
  if (s.empty() || s == "." || s == "..") return false;
  for (char c : s) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ||
                    c == '.' || extra.find(c) != std::string::npos;
    if (!ok) return false;
  }
  return true;
}

/// Absolute, so the plan means the same from any working folder (Snakemake's, a Slurm node's).
std::string resolve(const fs::path& base, const std::string& p) {
  if (p.empty()) return p;
  return fs::absolute(base / p).lexically_normal().string();
}

YAML::Node read_yaml(const std::string& path) {
  return yaml::parse_document(yaml::read_file_text(path, "the manifest"), path);
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, sep);) out.push_back(item);
  return out;
}

/// True when the dotted path names a scalar key of the default config.
bool config_has_key(const YAML::Node& node, const std::vector<std::string>& parts, std::size_t i) {
  if (!node.IsMap()) return false;
  const YAML::Node child = node[parts[i]];
  if (!child) return false;
  return i + 1 == parts.size() ? child.IsScalar() : config_has_key(child, parts, i + 1);
}

void set_key(YAML::Node node, const std::vector<std::string>& parts, std::size_t i,
             const std::string& value) {
  if (i + 1 == parts.size()) {
    node[parts[i]] = value;
    return;
  }
  set_key(node[parts[i]], parts, i + 1, value);
}

std::vector<std::string> read_scalars(const YAML::Node& node, const std::string& file,
                                      const std::string& name) {
  if (!node.IsSequence() || node.size() == 0) {
    throw_input_error(file, line_of(node), "'" + name + "' must be a non-empty list");
  }
  std::vector<std::string> out;
  for (const auto& item : node) {
    if (!item.IsScalar())
      throw_input_error(file, line_of(item), "'" + name + "[]' must be a value");
    out.push_back(item.Scalar());
  }
  return out;
}

void read_methods(const YAML::Node& node, const std::string& file, StudyManifest& m) {
  m.methods = read_scalars(node, file, "methods");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < m.methods.size(); ++i) {
    const std::string& name = m.methods[i];
    if (name != "lego" && name != "refined" && name != "gpf") {
      throw_input_error(file, line_of(node[i]),
                        "method '" + name + "' is not one of lego, refined, gpf");
    }
    if (!seen.insert(name).second) {
      throw_input_error(file, line_of(node[i]), "method '" + name + "' is listed twice");
    }
  }
}

void read_grid(const YAML::Node& node, const std::string& file, StudyManifest& m) {
  if (!node.IsMap()) throw_input_error(file, line_of(node), "'grid' must be a map of config keys");
  const YAML::Node defaults = YAML::Load(dump_config(Config{}));
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    // The resolved config writes the keys a back-end preset filled commented out.
    if (!config_has_key(defaults, split(key, '.'), 0) && !backend_preset_keys().count(key)) {
      throw_input_error(file, line_of(kv.first), "grid key '" + key + "' is not a config key");
    }
    if (key == "ground.method") {
      throw_input_error(file, line_of(kv.first), "ground.method is swept by 'methods', not grid");
    }
    if (!seen.insert(key).second) {
      throw_input_error(file, line_of(kv.first), "grid key '" + key + "' is given twice");
    }
    std::vector<std::string> values = read_scalars(kv.second, file, "grid." + key);
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!safe_name(values[i], "+")) {
        throw_input_error(file, line_of(kv.second[i]),
                          "grid value '" + values[i] + "' must be a plain number or name");
      }
    }
    m.grid.emplace_back(key, std::move(values));
  }
}

void check_sequence(const StudySequence& s, const std::string& file) {
  const auto fail = [&](const std::string& msg) { throw_input_error(file, s.line, msg); };
  if (!safe_name(s.name, "")) {
    fail("sequence 'name' '" + s.name + "' must be letters, digits, '_', '-' or '.'");
  }
  if (s.input.empty() == s.simulate.empty()) {
    fail("sequence '" + s.name + "' needs exactly one of 'input' and 'simulate'");
  }
  if (s.config.empty()) fail("sequence '" + s.name + "' needs a 'config'");
  const StudyReference& r = s.reference;
  if (!r.gps.empty() && !r.gt_poses.empty()) {
    fail("sequence '" + s.name + "': give one reference, 'gps' or 'gt_poses'");
  }
  if (r.gps.empty() && r.gt_poses.empty() && s.simulate.empty()) {
    fail("sequence '" + s.name + "' needs a reference: gps or gt_poses");
  }
  if (!s.frames.empty()) {
    const auto colon = s.frames.find(':');
    const auto digits = [](const std::string& t) {
      return t.find_first_not_of("0123456789") == std::string::npos;
    };
    if (colon == std::string::npos || !digits(s.frames.substr(0, colon)) ||
        !digits(s.frames.substr(colon + 1))) {
      fail("sequence '" + s.name + "': frames '" + s.frames + "' must be A:B, A: or :B");
    }
  }
}

void read_sequences(const YAML::Node& node, const std::string& file, StudyManifest& m) {
  if (!node.IsSequence() || node.size() == 0) {
    throw_input_error(file, line_of(node), "'sequences' must be a non-empty list");
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string prefix = "sequences[" + std::to_string(i) + "].";
    if (!node[i].IsMap())
      throw_input_error(file, line_of(node[i]), "'" + prefix + "' must be a map");
    StudySequence s;
    s.line = line_of(node[i]);
    yaml::YamlReader reader(node[i], file, prefix);
    visit(reader, s);
    reader.reject_unknown();
    check_sequence(s, file);
    if (!names.insert(s.name).second) {
      throw_input_error(file, s.line, "sequence name '" + s.name + "' is used twice");
    }
    m.sequences.push_back(s);
  }
}

}  // namespace

StudyManifest load_study_manifest(const std::string& path) {
  const YAML::Node root = read_yaml(path);
  if (!root.IsMap()) throw_input_error(path, 1, "a study manifest must be a map (sequences: ...)");
  StudyManifest m;
  m.file = path;
  std::set<std::string> seen;
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (!seen.insert(key).second) {
      throw_input_error(path, line_of(kv.first), "key '" + key + "' is given twice");
    }
    if (key == "sequences") {
      read_sequences(kv.second, path, m);
    } else if (key == "methods") {
      read_methods(kv.second, path, m);
    } else if (key == "grid") {
      read_grid(kv.second, path, m);
    } else {
      throw_input_error(path, line_of(kv.first),
                        "unknown key '" + key + "' (known: sequences, methods, grid)");
    }
  }
  if (!seen.count("sequences")) throw_input_error(path, 1, "the manifest has no 'sequences'");
  return m;
}

namespace {

/// The grid's points, the last key varying fastest; one empty point without a grid.
std::vector<std::vector<GridSetting>> grid_points(const StudyManifest& m) {
  std::vector<std::vector<GridSetting>> points{{}};
  for (const auto& [key, values] : m.grid) {
    std::vector<std::vector<GridSetting>> next;
    for (const auto& p : points) {
      for (const auto& v : values) {
        next.push_back(p);
        next.back().push_back({key, v});
      }
    }
    points = std::move(next);
  }
  return points;
}

std::string point_label(const std::vector<GridSetting>& settings) {
  if (settings.empty()) return "base";
  std::string label;
  for (const auto& s : settings) label += (label.empty() ? "" : ",") + s.key + "=" + s.value;
  return label;
}

/// The manifest line of a grid value, for an error about it.
int grid_line(const std::string& file, const GridSetting& s) {
  const YAML::Node grid = read_yaml(file)["grid"];
  const YAML::Node values = grid[s.key];
  for (const auto& v : values) {
    if (v.Scalar() == s.value) return line_of(v);
  }
  return line_of(grid);
}

/// The base config with the reference kind and the grid point's overrides, resolved.
std::string cell_config(const StudyManifest& m, const StudySequence& seq, const std::string& base,
                        const std::vector<GridSetting>& settings) {
  Config config = load_config(base);
  if (!seq.reference.kind.empty()) config.eval.reference = seq.reference.kind;
  if (settings.empty()) return dump_config(config);
  YAML::Node node = YAML::Load(dump_config(config));
  for (const auto& s : settings) set_key(node, split(s.key, '.'), 0, s.value);
  YAML::Emitter emitter;
  emitter << node;
  try {
    return dump_config(parse_config(emitter.c_str(), base));
  } catch (const Error& e) {
    const GridSetting& bad = settings.back();
    throw_input_error(m.file, grid_line(m.file, bad),
                      "grid point " + point_label(settings) + " on " + base + ": " + e.message());
  }
}

/// The reference with resolved paths; a simulated sequence defaults to its poses.tum.
StudyReference resolve_reference(const StudyReference& r, const fs::path& base) {
  StudyReference out = r;
  if (r.gps.empty() && r.gt_poses.empty()) out.gt_poses = "poses.tum";
  out.gps = resolve(base, out.gps);
  out.gt_poses = resolve(base, out.gt_poses);
  out.gt_times = resolve(base, out.gt_times);
  return out;
}

std::vector<std::string> reference_args(const StudyReference& r) {
  std::vector<std::string> args;
  if (!r.gps.empty()) args = {"--gps", r.gps};
  if (!r.gt_poses.empty()) args = {"--gt-poses", r.gt_poses};
  if (!r.gt_times.empty()) args.insert(args.end(), {"--gt-times", r.gt_times});
  return args;
}

StudyCell make_cell(const StudySequence& seq, const std::vector<GridSetting>& point,
                    const std::string& method, const fs::path& out, const fs::path& ref_base,
                    const std::string& input) {
  StudyCell c;
  c.input = input;
  c.sequence = seq.name;
  c.point = point_label(point);
  c.method = method;
  c.settings = point;
  c.id = seq.name + "/" + c.point + "/" + method;
  c.dir = (out / "cells" / c.id).string();
  c.config_path = (fs::path(c.dir) / "config.yaml").string();
  const std::string run_dir = (fs::path(c.dir) / "run").string();
  c.run_args = {"run",      "--config", c.config_path, "--input", c.input,
                "--ground", method,     "--out",       run_dir,   "--quiet"};
  if (!seq.frames.empty()) c.run_args.insert(c.run_args.end(), {"--frames", seq.frames});
  c.eval_args = {"eval", "--config", c.config_path, "--trajectory", run_dir + "/trajectory.tum"};
  c.reference = resolve_reference(seq.reference, ref_base);
  for (const std::string* f : {&c.reference.gps, &c.reference.gt_poses, &c.reference.gt_times}) {
    if (!f->empty()) c.reference_files.push_back(*f);
  }
  for (const auto& a : reference_args(c.reference)) c.eval_args.push_back(a);
  c.eval_args.insert(c.eval_args.end(), {"--method", method, "--sequence", seq.name, "--out",
                                         (fs::path(c.dir) / "eval").string()});
  return c;
}

StudySimulation make_simulation(const StudySequence& seq, const fs::path& base,
                                const fs::path& out) {
  StudySimulation s;
  s.name = seq.name;
  s.scenario = resolve(base, seq.simulate);
  s.out_dir = (out / "sim" / seq.name).string();
  // --force: an outdated simulation is rendered again over its earlier folder (simulate
  // replaces only a simulator output, and only when the new one is whole).
  s.args = {"simulate", "--scenario", s.scenario, "--out", s.out_dir, "--force"};
  const std::string end = seq.frames.substr(seq.frames.find(':') + 1);
  // Only the frames the cells read are simulated.
  if (!seq.frames.empty() && !end.empty()) s.args.insert(s.args.end(), {"--frames", end});
  return s;
}

}  // namespace

StudyPlan plan_study(const StudyManifest& m, const std::string& out_dir) {
  StudyPlan plan;
  const fs::path base = fs::path(m.file).parent_path();
  const fs::path out = fs::absolute(out_dir).lexically_normal();
  const auto points = grid_points(m);
  for (const StudySequence& seq : m.sequences) {
    fs::path ref_base = base;
    std::string input = resolve(base, seq.input);
    if (!seq.simulate.empty()) {
      plan.simulations.push_back(make_simulation(seq, base, out));
      input = ref_base = plan.simulations.back().out_dir;
    }
    const std::string config = resolve(base, seq.config);
    for (const auto& point : points) {
      const std::string text = cell_config(m, seq, config, point);
      for (const std::string& method : m.methods) {
        StudyCell c = make_cell(seq, point, method, out, ref_base, input);
        c.config_text = text;
        if (!seq.simulate.empty()) c.simulation = seq.name;
        plan.cells.push_back(std::move(c));
      }
    }
  }
  return plan;
}

std::string study_plan_json(const StudyPlan& plan) {
  nlohmann::ordered_json sims = nlohmann::ordered_json::array();
  for (const auto& s : plan.simulations) {
    sims.push_back(
        {{"name", s.name}, {"scenario", s.scenario}, {"out_dir", s.out_dir}, {"args", s.args}});
  }
  nlohmann::ordered_json cells = nlohmann::ordered_json::array();
  for (const auto& c : plan.cells) {
    cells.push_back({{"id", c.id},
                     {"dir", c.dir},
                     {"config", c.config_path},
                     {"input", c.input},
                     {"reference", c.reference_files},
                     {"simulation", c.simulation},
                     {"run_args", c.run_args},
                     {"eval_args", c.eval_args}});
  }
  return nlohmann::ordered_json{{"simulations", sims}, {"cells", cells}}.dump(2) + "\n";
}

namespace {

/// Leaves a file with the same bytes alone, so its time does not make Snakemake rerun a cell.
void write_if_changed(const std::string& path, const std::string& text) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream old;
  if (in) old << in.rdbuf();
  if (!in || old.str() != text) write_text_atomically(path, text);
}

}  // namespace

void write_study_plan(const StudyPlan& plan, const std::string& out_dir) {
  for (const StudyCell& c : plan.cells) {
    std::error_code ec;
    fs::create_directories(c.dir, ec);
    if (ec) throw_input_error(c.dir, -1, "cannot create the cell folder: " + ec.message());
    write_if_changed(c.config_path, c.config_text);
  }
  write_if_changed((fs::path(out_dir) / "plan.json").string(), study_plan_json(plan));
}

}  // namespace lidar_slam
