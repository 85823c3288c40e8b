# campus_slopes: a small UGV with a VLP-16 drives a loop of about 300 m around a campus
# block at up to 2 m/s, past buildings and trees, over two ramps of different gradients
# (8 % rising east across x = 30..50 m, 15 % rising north across y = 12..28 m), slowing in
# the turns. Mirrors the paper's campus experiments. Full length: 1845 frames (290 m).
name: campus_slopes
seed: 11
world_seed: 3
frames: 0
start_time: "2024-05-02 09:30:00"
sensor:
  model: vlp16
  noise_sigma: 0.025
  dropout: 0.01
  min_range: 0.8
  max_range: 100.0
  mount: {x: 0.1, y: 0.0, z: 0.6, roll: 0.0, pitch: 0.0, yaw: 0.0}
  lever_arm: {x: -0.2, y: 0.0, z: 0.9}
vehicle: {wheelbase: 0.6, track: 0.5}
path:
  speed: 2.0
  turn_radius: 6.0
  waypoints:
    - {x: 20.0, y: 0.0, speed: 1.5}
    - {x: 60.0, y: 0.0, speed: 2.0}
    - {x: 100.0, y: 0.0, speed: 1.2}
    - {x: 100.0, y: 25.0, speed: 2.0}
    - {x: 100.0, y: 50.0, speed: 1.2}
    - {x: 50.0, y: 50.0, speed: 2.0}
    - {x: 0.0, y: 50.0, speed: 1.2}
    - {x: 0.0, y: 25.0, speed: 2.0}
    - {x: 0.0, y: 0.0, speed: 1.2}
    - {x: 20.0, y: 0.0, speed: 1.5}
terrain:
  height: 0.0
  cell: 0.5
  surface: terrain
  road_width: 4.0
  sidewalk_width: 1.5
  slopes:
    - {direction_deg: 0.0, start: 30.0, length: 20.0, gradient: 0.08}
    - {direction_deg: 90.0, start: 12.0, length: 16.0, gradient: 0.15}
objects:
  boxes:
    - {x: 30.0, y: 25.0, length: 16.0, width: 14.0, height: 10.0}
    - {x: 70.0, y: 25.0, length: 20.0, width: 14.0, height: 14.0, yaw_deg: 5.0}
    - {x: 50.0, y: -14.0, length: 50.0, width: 10.0, height: 12.0}
    - {x: 30.0, y: 64.0, length: 30.0, width: 10.0, height: 9.0}
    - {x: 80.0, y: 65.0, length: 20.0, width: 12.0, height: 15.0}
    - {x: 115.0, y: 25.0, length: 10.0, width: 30.0, height: 8.0}
    - {x: -15.0, y: 25.0, length: 10.0, width: 24.0, height: 10.0}
  poles:
    - {x: 10.0, y: -3.5, radius: 0.1, height: 5.0}
    - {x: 40.0, y: -3.5, radius: 0.1, height: 5.0}
    - {x: 70.0, y: -3.5, radius: 0.1, height: 5.0}
    - {x: 103.5, y: 30.0, radius: 0.1, height: 5.0}
    - {x: 50.0, y: 53.5, radius: 0.1, height: 5.0}
  trees:
    - {x: 50.0, y: 8.0, height: 8.0, crown_radius: 3.0}
    - {x: 92.0, y: 42.0, height: 7.0, crown_radius: 2.5}
    - {x: 8.0, y: 42.0, height: 6.0, crown_radius: 2.0}
  cars:
    - {x: 60.0, y: 46.5, yaw_deg: 0.0}
    - {x: 66.0, y: 46.5, yaw_deg: 0.0}
    - {x: 96.0, y: 15.0, yaw_deg: 90.0}
  scatter:
    - {kind: tree, count: 40, x0: -25.0, y0: -25.0, x1: 125.0, y1: 75.0, min_path_distance: 4.0,
       size_min: 1.5, size_max: 3.0}
    - {kind: bush, count: 60, x0: -25.0, y0: -25.0, x1: 125.0, y1: 75.0, min_path_distance: 3.5,
       size_min: 0.3, size_max: 0.8}
gps:
  origin: {lat: 40.7447, lon: -74.0254, alt: 10.0}
  rate: 10.0
  sigma_horizontal: 0.015
  sigma_vertical: 0.03
  float_sigma_horizontal: 0.25
  float_sigma_vertical: 0.4
  clock_offset: 0.0
  float_stretches:
    - {start: 40.0, end: 55.0}
  lost_stretches:
    - {start: 90.0, end: 95.0}
