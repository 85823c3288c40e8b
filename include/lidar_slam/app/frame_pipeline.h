#pragma once
// A run's frames as a three-stage pipeline: read (in frame order), front end (several frames
// at once, each on its own buffers), then the caller's back end (in frame order, one frame at a
// time). The front end of a scan depends on that scan alone, so running the front ends of
// the next frames while the back end works on this one changes no output: the back end sees
// the same results in the same order as a plain loop over the frames would give it.
//
// Why: on KITTI 0005 the front end (projection, ground, segmentation, features) and reading
// take 60 % of a run's time (run.json stage_ms, perf), the back end's correspondence search
// a quarter; overlapping whole front ends with the back end is what lets one run use two
// cores. It runs in the caller's TBB task arena (task_arena.h), with as many frames in flight
// as that arena has threads, plus one.
#include <cstddef>
#include <functional>

#include "lidar_slam/frontend/front_end.h"
#include "lidar_slam/io/frame_source.h"

namespace lidar_slam {

/// One frame handed to the back end.
struct FrameWork {
  std::size_t index = 0;         ///< frame index in the source
  const FrontEndResult* result;  ///< the front end's output, valid during the call only
  double read_ms = 0.0;          ///< wall time of reading the frame
};

/// Frames [first, end) of `source` through `front_end` and then `back_end`, in order. Before
/// each frame `stopped()` is asked: once true, no later frame reaches the back end. An
/// error reading or front-ending frame i is thrown once the frames before it have been
/// through the back end (as a plain loop would throw it); an error of the back end is
/// thrown at once.
void for_each_frame(const FrameSource& source, std::size_t first, std::size_t end,
                    const FrontEnd& front_end, const std::function<bool()>& stopped,
                    const std::function<void(const FrameWork&)>& back_end);

}  // namespace lidar_slam
