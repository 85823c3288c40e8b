# Expected drift % per gated sequence and method, checked by tests/regression/run_gate.sh
# (lidar_slam compare --baseline). A method regresses when its drift % exceeds drift_pct +
# tolerance, and the tolerance is a tenth of drift_pct, at least 0.02 points
# (default_tolerance_pct, include/lidar_slam/eval/regression_gate.h) unless an entry gives
# tolerance_pct. The run is deterministic: a figure moves only when the code does, and a
# re-measured baseline goes in a commit of its own that says why. History: docs/CHANGELOG.md.
#
# Measured 2026-12-21 with tests/regression/run_gate.sh BUILD (main at 4c2c363). demo: all
# 150 frames (22.358 m), offroad_atv: all 1152 frames (671.526 m), both against the
# simulator's ground-truth poses (alignment origin); kitti_2011_09_26_drive_0005: 154 frames
# (71.357 m) against the OXTS reference eval.reference = ins (configs/hdl64e_kitti.yaml),
# IMU-to-LiDAR calib applied, alignment origin.
sequences:
  demo:
    lego: {drift_pct: 0.056}
    refined: {drift_pct: 0.146}
    gpf: {drift_pct: 0.132}
  offroad_atv:
    lego: {drift_pct: 2.647}
    refined: {drift_pct: 0.456}
    gpf: {drift_pct: 1.217}
  kitti_2011_09_26_drive_0005:
    lego: {drift_pct: 0.655}
    refined: {drift_pct: 0.581}
    gpf: {drift_pct: 0.590}
