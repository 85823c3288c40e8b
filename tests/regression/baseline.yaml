# Expected drift % per gated sequence and method, checked by tests/regression/run_gate.sh
# (lidar_slam compare --baseline). A method regresses when its drift % exceeds
# drift_pct + tolerance_pct; the run is deterministic, so the tolerance is headroom for
# legitimate numeric changes (compiler, platform, small algorithm changes): about 35 % of the
# value, at least 0.25 percentage points, rounded up to 0.05.
#
# Measured 2026-12-13 at commit b656202 (plus the working tree of that hour) with
#   tests/regression/run_gate.sh build-ev
# demo: full 150 frames, offroad_atv: first 200 frames, both against the simulator's
# ground-truth poses (alignment origin); kitti_2011_09_26_drive_0005: 154 frames against the
# OXTS reference eval.reference = ins (configs/hdl64e_kitti.yaml), IMU-to-LiDAR calib applied,
# alignment origin. Distances: demo 22.358 m, offroad_atv 118.228 m, kitti 71.357 m.
sequences:
  demo:
    lego: {drift_pct: 0.774, tolerance_pct: 0.30}
    refined: {drift_pct: 0.721, tolerance_pct: 0.25}
    gpf: {drift_pct: 0.615, tolerance_pct: 0.25}
  offroad_atv:
    lego: {drift_pct: 1.024, tolerance_pct: 0.40}
    refined: {drift_pct: 1.137, tolerance_pct: 0.40}
    gpf: {drift_pct: 1.588, tolerance_pct: 0.60}
  kitti_2011_09_26_drive_0005:
    lego: {drift_pct: 0.753, tolerance_pct: 0.30}
    refined: {drift_pct: 0.776, tolerance_pct: 0.30}
    gpf: {drift_pct: 0.759, tolerance_pct: 0.30}
