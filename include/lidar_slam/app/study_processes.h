#pragma once
// A fixed number of worker processes for `study`: each job is a short chain of lidar_slam
// commands (a cell's run then eval) in its own process group, its output in a log file. A
// SIGINT or SIGTERM to the study stops launching and is passed to every running job, whose
// commands then end as they do alone (exit 130, results marked incomplete).
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace lidar_slam {

struct ProcessJob {
  /// Each command's argv (argv[0] the executable); the next starts only if the last exited 0.
  std::vector<std::vector<std::string>> commands;
  std::string log;  ///< stdout and stderr of every command (truncated when the job starts)
};

struct ProcessResult {
  int exit_code = 0;     ///< the first failing command's code, 128 + signal if killed
  double seconds = 0.0;  ///< wall time of the whole chain
  long peak_rss_kb = 0;  ///< largest resident set of any of its commands (kB)
};

/// Runs the jobs in order with at most `workers` at a time and calls done(index, result) in
/// this process as each one ends. Returns false when a stop signal cut the jobs short (jobs
/// not started are skipped; running ones get SIGTERM and are waited for).
bool run_process_jobs(const std::vector<ProcessJob>& jobs, std::size_t workers,
                      const std::function<void(std::size_t, const ProcessResult&)>& done);

/// This process's executable (/proc/self/exe), what the cells run by default.
std::string current_executable();

}  // namespace lidar_slam
