#include "lidar_slam/app/study_runner.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "lidar_slam/app/study_aggregate.h"
#include "lidar_slam/app/study_processes.h"
#include "lidar_slam/common/atomic_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/report/ground_views.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream out;
  if (in) out << in.rdbuf();
  return out.str();
}

std::string hex_crc(const std::string& text) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%08x",
                crc32(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
  return buffer;
}

/// Names, sizes and modification times of a file or of every file under a folder: a changed,
/// added or removed input changes it without reading gigabytes of scans.
std::string listing(const fs::path& root) {
  std::ostringstream out;
  std::error_code ec;
  const auto entry_line = [&](const fs::path& p) {
    const auto time = fs::last_write_time(p, ec).time_since_epoch().count();
    out << p.lexically_relative(root).string() << " " << fs::file_size(p, ec) << " " << time
        << "\n";
  };
  if (!fs::is_directory(root, ec)) {
    if (fs::exists(root, ec)) entry_line(root);
    return out.str();
  }
  std::set<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (it->is_regular_file(ec)) files.insert(it->path());
  }
  for (const auto& f : files) entry_line(f);
  return out.str();
}

nlohmann::json cell_digests(const StudyCell& c, const std::string& binary_digest) {
  nlohmann::json settings = nlohmann::json::array();
  for (const auto& s : c.settings) settings.push_back({s.key, s.value});
  const nlohmann::json spec = {{"settings", settings}, {"run", c.run_args}, {"eval", c.eval_args}};
  std::string inputs = listing(c.input);
  for (const auto& f : c.reference_files) inputs += f + "\n" + listing(f);
  return {{"cell", hex_crc(spec.dump())},
          {"config", hex_crc(read_bytes(c.config_path))},
          {"inputs", hex_crc(inputs)},
          {"binary", binary_digest}};
}

bool json_says_complete(const fs::path& p, const nlohmann::json* digests) {
  const std::string text = read_bytes(p);
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("complete", false) != true) return false;
  return digests == nullptr || (j.contains("digests") && j["digests"] == *digests);
}

bool cell_done(const StudyCell& c, const nlohmann::json& digests) {
  const fs::path dir(c.dir);
  return json_says_complete(dir / "cell.json", &digests) &&
         json_says_complete(dir / "run" / "run.json", nullptr) &&
         fs::exists(dir / "eval" / "result.json");
}

void write_cell_json(const StudyCell& c, const nlohmann::json& digests, const ProcessResult& r) {
  const nlohmann::ordered_json j = {{"id", c.id},
                                    {"complete", true},
                                    {"digests", digests},
                                    {"seconds", r.seconds},
                                    {"peak_rss_kb", r.peak_rss_kb},
                                    {"run_args", c.run_args},
                                    {"eval_args", c.eval_args}};
  write_text_atomically((fs::path(c.dir) / "cell.json").string(), j.dump(2) + "\n");
}

/// Removes what an earlier, unfinished or outdated attempt left, so the cell starts as alone.
void clear_cell(const StudyCell& c) {
  std::error_code ec;
  for (const char* name : {"cell.json", "run", "eval", "log.txt"}) {
    fs::remove_all(fs::path(c.dir) / name, ec);
  }
}

std::vector<std::string> with_binary(const std::string& binary, std::vector<std::string> args) {
  args.insert(args.begin(), binary);
  return args;
}

struct Phase {
  std::size_t reused = 0, ran = 0;
  std::vector<std::string> failed;
  bool interrupted = false;
};

Phase run_simulations(const StudyPlan& plan, const StudyOptions& o, const std::string& binary,
                      const std::string& binary_digest) {
  Phase phase;
  std::vector<ProcessJob> jobs;
  std::vector<std::pair<const StudySimulation*, nlohmann::json>> pending;
  for (const StudySimulation& s : plan.simulations) {
    const nlohmann::json digests = {{"scenario", hex_crc(read_bytes(s.scenario))},
                                    {"args", hex_crc(nlohmann::json(s.args).dump())},
                                    {"binary", binary_digest}};
    if (json_says_complete(s.out_dir + ".json", &digests) &&
        fs::exists(fs::path(s.out_dir) / "scenario.yaml")) {
      ++phase.reused;
      continue;
    }
    // Cleared like a cell: simulate refuses to write over a folder it did not finish.
    std::error_code ec;
    fs::remove(s.out_dir + ".json", ec);
    fs::remove_all(s.out_dir, ec);
    fs::create_directories(fs::path(s.out_dir).parent_path(), ec);
    jobs.push_back({{with_binary(binary, s.args)}, s.out_dir + ".log"});
    pending.emplace_back(&s, digests);
  }
  phase.interrupted = !run_process_jobs(jobs, o.jobs, [&](std::size_t i, const ProcessResult& r) {
    if (r.exit_code != 0) {
      phase.failed.push_back("simulation " + pending[i].first->name + ": exit " +
                             std::to_string(r.exit_code) + " (see " + jobs[i].log + ")");
      return;
    }
    const nlohmann::json j = {{"complete", true}, {"digests", pending[i].second}};
    write_text_atomically(pending[i].first->out_dir + ".json", j.dump(2) + "\n");
    ++phase.ran;
  });
  return phase;
}

Phase run_cells(const StudyPlan& plan, const StudyOptions& o, const std::string& binary,
                const std::string& binary_digest) {
  Phase phase;
  std::vector<ProcessJob> jobs;
  std::vector<std::pair<const StudyCell*, nlohmann::json>> pending;
  for (const StudyCell& c : plan.cells) {
    const nlohmann::json digests = cell_digests(c, binary_digest);
    if (cell_done(c, digests)) {
      ++phase.reused;
      continue;
    }
    clear_cell(c);
    jobs.push_back({{with_binary(binary, c.run_args), with_binary(binary, c.eval_args)},
                    (fs::path(c.dir) / "log.txt").string()});
    pending.emplace_back(&c, digests);
  }
  phase.interrupted = !run_process_jobs(jobs, o.jobs, [&](std::size_t i, const ProcessResult& r) {
    if (r.exit_code != 0) {
      if (r.exit_code != exit_code::kInterrupted) {
        phase.failed.push_back(pending[i].first->id + ": exit " + std::to_string(r.exit_code) +
                               " (see " + jobs[i].log + ")");
      }
      return;
    }
    write_cell_json(*pending[i].first, pending[i].second, r);
    ++phase.ran;
  });
  return phase;
}

std::string outcome_summary(const StudyOutcome& out, const std::string& out_dir) {
  std::ostringstream s;
  s << "study: " << out.cells << " cells, " << out.reused << " done before and unchanged, "
    << out.ran << " run now";
  if (!out.failed.empty()) s << ", " << out.failed.size() << " FAILED";
  s << "\n";
  for (const auto& f : out.failed) s << "  failed: " << f << "\n";
  if (out.interrupted) {
    s << "study INTERRUPTED: finished cells are kept (cell.json); run the same command again "
         "to resume. No aggregate written.\n";
  } else if (out.failed.empty()) {
    s << "wrote " << out_dir << "/aggregate/{report.md, summary.md, summary.csv, "
      << "drift_by_sequence.svg, <sequence>/table.md ...}\n";
  }
  return s.str();
}

}  // namespace

StudyOutcome run_study(const StudyManifest& manifest, const StudyOptions& options) {
  if (options.out_dir.empty()) throw_usage_error("--out DIR is required");
  StudyOptions o = options;
  if (o.jobs == 0) o.jobs = std::max(1u, std::thread::hardware_concurrency());
  const std::string binary = o.binary.empty() ? current_executable() : o.binary;
  const std::string binary_digest = hex_crc(read_bytes(binary));
  const StudyPlan plan = plan_study(manifest, o.out_dir);
  write_study_plan(plan, o.out_dir);
  StudyOutcome out;
  out.cells = plan.cells.size();
  Phase sims = run_simulations(plan, o, binary, binary_digest);
  out.failed = sims.failed;
  out.interrupted = sims.interrupted;
  if (!out.interrupted && out.failed.empty()) {
    Phase cells = run_cells(plan, o, binary, binary_digest);
    out.reused = cells.reused;
    out.ran = cells.ran;
    out.failed = cells.failed;
    out.interrupted = cells.interrupted;
  }
  if (!out.interrupted && out.failed.empty()) {
    aggregate_study(manifest, o.out_dir, (fs::path(o.out_dir) / "aggregate").string());
  }
  out.summary = outcome_summary(out, o.out_dir);
  return out;
}

}  // namespace lidar_slam
