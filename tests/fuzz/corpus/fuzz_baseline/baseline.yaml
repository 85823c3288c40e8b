# Expected drift % per gated sequence and method, checked by tests/regression/run_gate.sh
# (lidar_slam compare --baseline). A method regresses when its drift % exceeds
# drift_pct + tolerance_pct; the run is deterministic, so the tolerance is headroom for
# legitimate numeric changes (compiler, platform, small algorithm changes): about 35 % of the
# value, at least 0.25 percentage points, rounded up to 0.05.
#
# Measured 2026-12-14 (session 7) with
#   tests/regression/run_gate.sh BUILD
# demo: full 150 frames, offroad_atv: first 200 frames, both against the simulator's
# ground-truth poses (alignment origin); kitti_2011_09_26_drive_0005: 154 frames against the
# OXTS reference eval.reference = ins (configs/hdl64e_kitti.yaml), IMU-to-LiDAR calib applied,
# alignment origin. Distances: demo 22.358 m, offroad_atv 118.228 m, kitti 71.357 m.
# Since the figures before (demo 0.056/0.146/0.132, offroad_atv 0.365/0.492/0.322, kitti
# 0.652/0.581/0.588): the less-flat rows' voxels in the order they first appear along the row
# instead of sorted as pcl::VoxelGrid leaves them (the same voxels and means; only the cloud's
# order, and with it float rounding, changed). The odometry's own k-d tree left every figure
# unchanged. The same for the map and scan clouds gave demo 0.068/0.142/0.085, offroad_atv
# 0.406/0.497/0.180, kitti 0.622/0.575/0.576, but the 1000-frame trail 0.684 % instead of
# 0.458 and the campus 0.191 instead of 0.120, so they keep PCL's order.
# Before those (demo 0.089/0.100/0.111, offroad_atv 0.330/0.508/1.702, kitti
# 0.656/0.577/0.590, lego/refined/gpf): the edge map's voxel 0.2 -> 0.4 m by default (the
# KITTI config already had 0.4), the fits' own eigen-decomposition, the last LM step judged on
# its cost alone, and the voxel grids by hand (same voxels as pcl::VoxelGrid, sums in another
# order).
# Measured 2026-12-13 (third session of the day) after scan-to-map matching began to rank
# each point's kept map candidates again instead of searching, where they provably hold its
# k nearest (CloudMatcher; the trajectories are byte-identical to searching every time).
# Those figures were the ones of searching every point at every association.
# Before, with the approximate 1 cm reuse (mapping.reassociate_distance 0.01): demo
# 0.072/0.083/0.102, offroad_atv 0.297/0.516/2.247, kitti 0.671/0.586/0.574.
# Before that approximation the figures were today's. gpf on
# offroad_atv moves most with any small change (2.54 -> 1.70 -> 2.25 %): its ground on the
# tilted mount over rolling terrain is poor (recall 0.25, docs/ALGORITHMS.md), so its
# tolerance is wider.
# Before keyframe_distance went from 0.3 to 0.6 m (f470061): demo 0.096/0.147/0.186,
# offroad_atv 0.453/0.569/2.537.
# Earlier baseline (before the scan-to-map changes of 09d024e/acba7b2): demo 0.774/0.721/0.615,
# offroad_atv 1.024/1.137/1.588, kitti 0.753/0.776/0.759 (lego/refined/gpf).
sequences:
  demo:
    lego: {drift_pct: 0.056, tolerance_pct: 0.25}
    refined: {drift_pct: 0.146, tolerance_pct: 0.25}
    gpf: {drift_pct: 0.132, tolerance_pct: 0.25}
  offroad_atv:
    lego: {drift_pct: 0.371, tolerance_pct: 0.25}
    refined: {drift_pct: 0.492, tolerance_pct: 0.25}
    gpf: {drift_pct: 0.324, tolerance_pct: 0.80}
  kitti_2011_09_26_drive_0005:
    lego: {drift_pct: 0.655, tolerance_pct: 0.25}
    refined: {drift_pct: 0.581, tolerance_pct: 0.25}
    gpf: {drift_pct: 0.590, tolerance_pct: 0.25}
