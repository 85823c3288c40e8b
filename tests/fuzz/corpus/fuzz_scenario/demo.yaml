# demo: a short street corner for the README's first command (about 150 VLP-16 frames).
# A small vehicle drives 14 m east along a road, turns left and climbs a gentle ramp north,
# between buildings, trees, poles and parked cars. RTK-GPS with one float and one lost stretch.
name: demo
seed: 1
world_seed: 7
frames: 150
start_time: "2024-05-01 12:00:00"
sensor:
  model: vlp16
  noise_sigma: 0.02
  dropout: 0.005
  min_range: 1.0
  max_range: 100.0
  mount: {x: 0.0, y: 0.0, z: 1.0, roll: 0.0, pitch: 0.0, yaw: 0.0}
  lever_arm: {x: -0.3, y: 0.0, z: 1.3}
vehicle: {wheelbase: 1.6, track: 1.2}
path:
  speed: 1.5
  turn_radius: 4.0
  waypoints:
    - {x: 0.0, y: 0.0}
    - {x: 14.0, y: 0.0}
    - {x: 14.0, y: 16.0}
terrain:
  height: 0.0
  cell: 0.5
  surface: terrain
  road_width: 6.0
  sidewalk_width: 2.0
  slopes:
    - {direction_deg: 90.0, start: 5.0, length: 8.0, gradient: 0.06}
objects:
  boxes:
    - {x: 7.0, y: -11.0, length: 22.0, width: 8.0, height: 8.0}
    - {x: 2.0, y: 13.0, length: 12.0, width: 10.0, height: 12.0}
    - {x: 24.0, y: 9.0, length: 8.0, width: 24.0, height: 10.0, yaw_deg: 3.0}
    - {x: -14.0, y: 0.0, length: 6.0, width: 14.0, height: 6.0}
  trees:
    - {x: 3.0, y: 5.8, height: 6.0, crown_radius: 1.8}
    - {x: 9.0, y: 6.0, height: 7.0, crown_radius: 2.0}
    - {x: 18.0, y: 3.0, height: 5.5, crown_radius: 1.5}
    - {x: 18.0, y: 11.0, height: 6.5, crown_radius: 1.8}
  poles:
    - {x: 4.0, y: -4.5, radius: 0.1, height: 5.0}
    - {x: 11.0, y: -4.5, radius: 0.1, height: 5.0}
    - {x: 9.5, y: 4.6, radius: 0.08, height: 3.0}
  cars:
    - {x: 6.0, y: -2.2, yaw_deg: 0.0}
    - {x: 16.2, y: 9.0, yaw_deg: 90.0}
  scatter:
    - {kind: bush, count: 25, x0: -25.0, y0: -30.0, x1: 45.0, y1: 40.0, min_path_distance: 6.0,
       size_min: 0.4, size_max: 1.0}
gps:
  origin: {lat: 47.3769, lon: 8.5417, alt: 450.0}
  rate: 10.0
  sigma_horizontal: 0.015
  sigma_vertical: 0.03
  float_sigma_horizontal: 0.3
  float_sigma_vertical: 0.5
  clock_offset: 0.0
  float_stretches:
    - {start: 6.0, end: 8.0}
  lost_stretches:
    - {start: 11.0, end: 12.0}
