# Velodyne HDL-64E S2 as mounted on the KITTI car (1.73 m above the road, level).
# Two laser blocks with different vertical spacing: the rows come from a per-row elevation
# table (or from the scan order of the points), not from a linear formula.
# KITTI clouds are already motion-compensated, so de-skew stays off.
sensor:
  name: HDL-64E (KITTI)
  rows: 64
  columns: 1800
  elevation_bottom_deg: -24.9
  elevation_resolution_deg: 0.427
  min_range: 2.0
  max_range: 120.0
  scan_period: 0.1
ground:
  method: refined
  lego: {ground_scan_index: 50, sensor_mount_angle_deg: 0.0, slope_threshold_deg: 10.0}
  refined: {seed_row_fraction: 0.25, angle_threshold_deg: 10.0, min_cluster_size: 100,
            max_height_step: 0.05, max_row_step: 0.5, wall_angle_deg: 45.0}
  gpf: {segments: 3, iterations: 3, num_lpr: 20, seed_threshold: 0.4, distance_threshold: 0.2,
        sensor_height: 1.73}
odometry:
  deskew: false
mapping:
  every_n_frames: 1
  # The HDL-64E gives four times the VLP-16's points: a keyframe every metre and map voxels
  # twice LeGO's size keep the local map (and the time per frame) in the same range.
  # Measured on drive 0005 (docs/PERFORMANCE.md): 0.70 % -> 0.58 % drift, 16 -> 25 Hz.
  keyframe_distance: 1.0
  corner_leaf: 0.4
  surf_leaf: 0.8
