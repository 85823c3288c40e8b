#include "lidar_slam/app/study_processes.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <map>
#include <thread>

#include "lidar_slam/app/stop_signal.h"
#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

using Clock = std::chrono::steady_clock;

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

/// In the forked job: one command, waited for. Only fork/exec/wait/_exit after the fork.
int run_command(const std::vector<char*>& argv) {
  const pid_t pid = fork();
  if (pid < 0) return 1;
  if (pid == 0) {
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return 1;
  }
  return exit_code_of(status);
}

[[noreturn]] void job_main(const std::vector<std::vector<char*>>& commands, const char* log) {
  setpgid(0, 0);
  const int fd = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    close(fd);
  }
  const int null_fd = open("/dev/null", O_RDONLY);
  if (null_fd >= 0) dup2(null_fd, STDIN_FILENO);
  for (const auto& argv : commands) {
    const int code = run_command(argv);
    if (code != 0) _exit(code);
  }
  _exit(0);
}

/// argv arrays built before the fork, so the child allocates nothing.
std::vector<std::vector<char*>> c_argv(const ProcessJob& job) {
  std::vector<std::vector<char*>> out;
  for (const auto& cmd : job.commands) {
    std::vector<char*> argv;
    for (const auto& a : cmd) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    out.push_back(std::move(argv));
  }
  return out;
}

pid_t start_job(const ProcessJob& job) {
  const auto argv = c_argv(job);
  const pid_t pid = fork();
  if (pid < 0) throw Error(ErrorKind::kInternal, std::string("fork failed: ") + strerror(errno));
  if (pid == 0) job_main(argv, job.log.c_str());
  setpgid(pid, pid);  // also here, so a signal sent right after the fork reaches the group
  return pid;
}

struct Running {
  std::size_t index = 0;
  Clock::time_point start;
};

}  // namespace

bool run_process_jobs(const std::vector<ProcessJob>& jobs, std::size_t workers,
                      const std::function<void(std::size_t, const ProcessResult&)>& done) {
  StopOnSignal stop;
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  bool forwarded = false;
  while (next < jobs.size() || !running.empty()) {
    while (!stop.requested() && running.size() < std::max<std::size_t>(workers, 1) &&
           next < jobs.size()) {
      running[start_job(jobs[next])] = {next, Clock::now()};
      ++next;
    }
    if (stop.requested() && !forwarded) {
      for (const auto& [pid, r] : running) kill(-pid, SIGTERM);
      forwarded = true;
    }
    if (running.empty()) break;
    int status = 0;
    struct rusage usage {};
    const pid_t pid = wait4(-1, &status, WNOHANG, &usage);
    if (pid < 0 && errno != EINTR) {
      throw Error(ErrorKind::kInternal, std::string("wait failed: ") + strerror(errno));
    }
    if (pid <= 0) {
      // Polled, not blocked: a signal that lands just before a blocking wait would go
      // unnoticed until some job ended.
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    const Running r = running.at(pid);
    running.erase(pid);
    ProcessResult result;
    result.exit_code = exit_code_of(status);
    result.seconds = std::chrono::duration<double>(Clock::now() - r.start).count();
    result.peak_rss_kb = usage.ru_maxrss;
    done(r.index, result);
  }
  return !stop.requested();
}

std::string current_executable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error(ErrorKind::kInternal, "cannot find this program: " + ec.message());
  return p.string();
}

}  // namespace lidar_slam
