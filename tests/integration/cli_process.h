#pragma once
// Runs the lidar_slam executable as a child process for the reliability tests: its stderr is
// read through a pipe (the progress bar says how many frames are done), signals can be sent
// mid-run, and a file-size limit can stand in for a full disk.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace lidar_slam::testing {

struct ChildOptions {
  /// RLIMIT_FSIZE in bytes (0 = none): writes beyond it fail with EFBIG, as on a full disk.
  rlim_t file_size_limit = 0;
  /// "NAME=value" entries set in the child's environment.
  std::vector<std::string> env;
};

class CliProcess {
 public:
  CliProcess(const std::vector<std::string>& args, const ChildOptions& options = {}) {
    int fds[2];
    if (pipe(fds) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(fds[1], STDERR_FILENO);
      const int null = open("/dev/null", O_WRONLY);
      dup2(null, STDOUT_FILENO);
      close(fds[0]);
      close(fds[1]);
      if (options.file_size_limit > 0) {
        // Ignored, the write fails with EFBIG instead of the signal killing the process.
        signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{options.file_size_limit, options.file_size_limit};
        setrlimit(RLIMIT_FSIZE, &limit);
      }
      for (const std::string& e : options.env) putenv(const_cast<char*>(e.c_str()));
      std::vector<char*> argv;
      static std::string binary = LIDAR_SLAM_BINARY;
      argv.push_back(binary.data());
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(binary.c_str(), argv.data());
      _exit(127);
    }
    close(fds[1]);
    err_fd_ = fds[0];
  }
  ~CliProcess() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (err_fd_ >= 0) close(err_fd_);
  }
  CliProcess(const CliProcess&) = delete;
  CliProcess& operator=(const CliProcess&) = delete;

  bool started() const { return pid_ > 0 && err_fd_ >= 0; }
  const std::string& stderr_text() const { return err_; }
  void send(int signal_number) const { kill(pid_, signal_number); }

  /// Reads stderr until `done(text so far)` holds, the child closes stderr, or the timeout.
  bool read_until(const std::function<bool(const std::string&)>& done, double timeout_s) {
    const auto deadline = now() + timeout_s;
    while (!done(err_)) {
      const double left = deadline - now();
      if (left <= 0 || !read_some(static_cast<int>(left * 1000) + 1)) return done(err_);
    }
    return true;
  }

  /// Drains stderr and waits for the exit; the exit code, 128 + signal when killed by one, or
  /// -1 on timeout (the child is then killed).
  int wait(double timeout_s) {
    const auto deadline = now() + timeout_s;
    while (now() < deadline) {
      read_some(50);
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        while (read_some(0)) {
        }
        if (WIFEXITED(status)) return WEXITSTATUS(status);
        return 128 + WTERMSIG(status);
      }
    }
    return -1;
  }

 private:
  static double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  // False at end of file or when nothing arrived within timeout_ms.
  bool read_some(int timeout_ms) {
    pollfd p{err_fd_, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) <= 0) return false;
    char buffer[4096];
    const ssize_t n = read(err_fd_, buffer, sizeof buffer);
    if (n <= 0) return false;
    err_.append(buffer, static_cast<std::size_t>(n));
    return true;
  }

  pid_t pid_ = -1;
  int err_fd_ = -1;
  bool exited_ = false;
  std::string err_;
};

/// How one run of the CLI ended: its exit code (as CliProcess::wait gives it) and its stderr.
struct CliOutcome {
  int code = -1;
  std::string err;
};

/// Runs the CLI with `args` to its end (killed after `timeout_s`) and returns how it ended.
inline CliOutcome run_to_end(const std::vector<std::string>& args, double timeout_s = 120,
                             const ChildOptions& options = {}) {
  CliProcess child(args, options);
  CliOutcome outcome;
  outcome.code = child.wait(timeout_s);
  outcome.err = child.stderr_text();
  return outcome;
}

/// Runs `command` through the shell and returns its exit code, or -1 when it did not exit
/// (killed by a signal). For command lines with redirections and pipes; run_to_end runs the
/// CLI itself and reads its stderr.
inline int shell_exit_code(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Frames done according to the last progress bar update ("[###...] 12/154"), or 0.
inline std::size_t frames_done(const std::string& text) {
  const std::size_t slash = text.rfind('/');
  if (slash == std::string::npos) return 0;
  const std::size_t bracket = text.rfind("] ", slash);
  if (bracket == std::string::npos) return 0;
  try {
    return std::stoul(text.substr(bracket + 2, slash - bracket - 2));
  } catch (const std::exception&) {
    return 0;
  }
}

}  // namespace lidar_slam::testing
