#pragma once
// Ctrl-C / SIGTERM as a request to stop: while a StopOnSignal exists the signals only raise a
// flag, and the long loops (a run's frames, compare's methods) check it between steps and end
// with what they have, marked incomplete.
#include <csignal>

namespace lidar_slam {

/// Installs the handlers for its lifetime. Guards nest: the outermost one clears the flag when
/// it starts, inner ones keep it, so a stop requested during one run of `compare` still holds
/// for the runs after it. The previous handlers come back when the outermost guard ends.
class StopOnSignal {
 public:
  StopOnSignal();
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;
  /// True once SIGINT or SIGTERM arrived under the outermost guard.
  bool requested() const;

 private:
  bool outermost_ = false;
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace lidar_slam
