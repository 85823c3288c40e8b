#pragma once
// The reference as an evaluation used it, written as TUM so that evo (or `eval --gt-poses`)
// can recompute the figures from the same data: one pose per matched frame, at the frame's
// own time, in the frame the trajectory was compared in.
#include <string>

#include "lidar_slam/common/trajectory.h"
#include "lidar_slam/eval/evaluate.h"

namespace lidar_slam {

/// One pose per matched frame of `result`: the reference interpolated at the frame (as
/// associate() did) and placed at the evaluated body (move_reference_to_body) when oriented,
/// else the antenna's position with the identity rotation. Stamped with the trajectory's own
/// time of that frame (the clock offset undone), so a tool pairing equal stamps pairs them
/// 1:1 with `trajectory`.
Trajectory associated_reference(const Trajectory& trajectory, const EvalResult& result);

/// TUM text of associated_reference, after '#' lines naming the source, the frame, the clock
/// and, for a position-only reference, that its rotations carry nothing.
std::string reference_export_tum(const Trajectory& trajectory, const EvalResult& result);

}  // namespace lidar_slam
