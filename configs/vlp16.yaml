# Velodyne VLP-16 (Puck), 16 beams -15..+15 deg, 10 Hz, 0.2 deg azimuth steps.
# Every key not given here keeps its documented default (include/lidar_slam/config/, or the
# config.yaml written into every results folder).
sensor:
  name: VLP-16
  rows: 16
  columns: 1800
  elevation_bottom_deg: -15.0
  elevation_resolution_deg: 2.0
  min_range: 1.0
  max_range: 100.0
  scan_period: 0.1
  mount: {x: 0.0, y: 0.0, z: 0.0, roll: 0.0, pitch: 0.0, yaw: 0.0}
  gps_antenna: {x: 0.0, y: 0.0, z: 0.0}
ground:
  method: refined
  lego: {ground_scan_index: 7, sensor_mount_angle_deg: 0.0, slope_threshold_deg: 10.0}
  refined: {seed_row_fraction: 0.25, angle_threshold_deg: 10.0, min_cluster_size: 100,
            max_height_step: 0.05, max_row_step: 0.5, wall_angle_deg: 45.0}
  gpf: {segments: 3, iterations: 3, num_lpr: 20, seed_threshold: 0.4, distance_threshold: 0.2,
        sensor_height: 0.5}
odometry:
  deskew: false
mapping:
  every_n_frames: 1
