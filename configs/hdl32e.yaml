# Velodyne HDL-32E, 32 beams -30.67..+10.67 deg (1.333 deg steps), 5 to 20 Hz.
# The firings a turn depend on the rate (about 2170 at 10 Hz, 1084 at 20 Hz), so columns, rows
# and elevations are `auto`: taken from the first scans and reported in run.json. A fixed
# 1800 left every other column of a 20 Hz scan empty and the run lost 38 of 39 frames.
sensor:
  name: HDL-32E
  rows: auto
  columns: auto
  min_range: 1.0
  max_range: 100.0
  scan_period: 0.1
ground:
  method: refined
  lego: {ground_scan_index: 20, sensor_mount_angle_deg: 0.0, slope_threshold_deg: 10.0}
  refined: {seed_row_fraction: 0.25, angle_threshold_deg: 10.0, min_cluster_size: 100,
            max_height_step: 0.05, max_row_step: 0.5, wall_angle_deg: 45.0}
  gpf: {sensor_height: 1.5}
