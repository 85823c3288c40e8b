#include "lidar_slam/app/stop_signal.h"

#include <atomic>

namespace lidar_slam {
namespace {

volatile std::sig_atomic_t g_stop_requested = 0;
// Guards alive; only the outermost installs and restores the handlers. Atomic: compare --jobs
// runs its methods (each holding a guard) on threads.
std::atomic<int> g_guards{0};
extern "C" void request_stop(int) { g_stop_requested = 1; }

}  // namespace

StopOnSignal::StopOnSignal() : outermost_(g_guards++ == 0) {
  if (!outermost_) return;
  g_stop_requested = 0;
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &old_int_);
  sigaction(SIGTERM, &action, &old_term_);
}

StopOnSignal::~StopOnSignal() {
  --g_guards;
  if (!outermost_) return;
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

bool StopOnSignal::requested() const { return g_stop_requested != 0; }

}  // namespace lidar_slam
