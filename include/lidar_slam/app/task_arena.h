#pragma once
// The one pool of threads a command works on (`--jobs N`): compare's methods and each run's
// frame pipeline (frame_pipeline.h) are tasks of the same TBB task arena, so N caps the
// threads of the whole command, and a thread whose own work is done helps with what is left.
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <cstddef>

namespace lidar_slam {

/// fn() in a task arena of `threads` threads (the calling thread among them; more than the
/// machine's cores get no more than the cores), or, with 0, in the arena it is called from.
template <class Fn>
auto in_task_arena(std::size_t threads, Fn&& fn) {
  if (threads == 0) return fn();
  // Capped here, not only by TBB's pool: the frame pipeline keeps a frame's buffers per
  // thread of the arena (frames_in_flight), and threads beyond the cores would only hold memory.
  const auto cores = static_cast<std::size_t>(std::max(tbb::info::default_concurrency(), 1));
  tbb::task_arena arena(static_cast<int>(std::min(threads, cores)));
  return arena.execute(fn);
}

}  // namespace lidar_slam
