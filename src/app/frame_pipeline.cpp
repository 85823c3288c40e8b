#include "lidar_slam/app/frame_pipeline.h"

#include <oneapi/tbb/parallel_pipeline.h>
#include <oneapi/tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <vector>

namespace lidar_slam {
namespace {

/// A frame in flight, on storage reused by every frame that takes this slot: scans and front
/// end buffers are megabytes, and allocating them anew every frame costs page faults.
struct Slot {
  Scan scan;
  FrontEndResult result;
  double read_ms = 0.0;
  std::exception_ptr error;  ///< reading or the front end failed: thrown in frame order
};

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

/// As many frames in flight as threads, plus one so that reading need not wait for the
/// back end; one alone without a second thread (the buffers of the plain loop).
std::size_t frames_in_flight() {
  const auto threads = static_cast<std::size_t>(tbb::this_task_arena::max_concurrency());
  return threads <= 1 ? 1 : threads + 1;
}

}  // namespace

void for_each_frame(const FrameSource& source, std::size_t first, std::size_t end,
                    const FrontEnd& front_end, const std::function<bool()>& stopped,
                    const std::function<void(const FrameWork&)>& back_end) {
  // Slot i % n is free when frame i is read: at most n frames are in flight, and the last
  // stage finishes them in order, so frame i - n has left it.
  const std::size_t n = frames_in_flight();
  std::vector<Slot> slots(n);
  std::size_t next = first;
  bool failed = false;              // a frame could not be read: read no more
  std::atomic<bool> halted{false};  // stopped() was true: no later frame reaches the back end
  auto read = [&](tbb::flow_control& control) -> std::size_t {
    if (next >= end || failed || halted || stopped()) {
      control.stop();
      return 0;
    }
    Slot& s = slots[(next - first) % n];
    s.error = nullptr;
    const auto start = std::chrono::steady_clock::now();
    try {
      source.read(next, s.scan);
    } catch (...) {
      s.error = std::current_exception();
      failed = true;
    }
    s.read_ms = ms_since(start);
    return next++;
  };
  auto front = [&](std::size_t i) -> std::size_t {
    Slot& s = slots[(i - first) % n];
    if (s.error) return i;
    try {
      front_end.process(s.scan, s.result);
    } catch (...) {
      s.error = std::current_exception();
    }
    return i;
  };
  auto back = [&](std::size_t i) {
    Slot& s = slots[(i - first) % n];
    if (halted || stopped()) {
      halted = true;
      return;
    }
    if (s.error) std::rethrow_exception(s.error);
    back_end({i, &s.result, s.read_ms});
  };
  // Isolated: a thread waiting here for this run's frames takes no other task of the arena
  // (another method's run), so each run's stages finish without waiting on another's.
  tbb::this_task_arena::isolate([&] {
    tbb::parallel_pipeline(
        n, tbb::make_filter<void, std::size_t>(tbb::filter_mode::serial_in_order, read) &
               tbb::make_filter<std::size_t, std::size_t>(tbb::filter_mode::parallel, front) &
               tbb::make_filter<std::size_t, void>(tbb::filter_mode::serial_in_order, back));
  });
}

}  // namespace lidar_slam
