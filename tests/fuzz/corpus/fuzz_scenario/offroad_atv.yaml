# offroad_atv: an ATV with a VLP-16 mounted tilted (7 degrees pitched forward, 2 degrees
# rolled) drives a trail of about 670 m (the paper's ATV run was 669.93 m) over rolling
# ground with bushes and a few trees at 5-7 m/s, with an RTK-GPS log that has float and
# lost stretches. Full length: 670.0 m, 1152 frames.
name: offroad_atv
seed: 31
world_seed: 9
frames: 0
start_time: "2024-05-04 10:15:00"
sensor:
  model: vlp16
  noise_sigma: 0.03
  dropout: 0.01
  min_range: 1.0
  max_range: 100.0
  mount: {x: 0.3, y: 0.0, z: 1.2, roll: 2.0, pitch: 7.0, yaw: 0.0}
  lever_arm: {x: -0.3, y: 0.0, z: 1.5}
vehicle: {wheelbase: 1.3, track: 1.0}
path:
  speed: 6.0
  turn_radius: 12.0
  waypoints:
    - {x: 0.0, y: 0.0, speed: 5.0}
    - {x: 120.0, y: 10.0, speed: 7.0}
    - {x: 190.0, y: 70.0, speed: 5.5}
    - {x: 150.0, y: 150.0, speed: 6.5}
    - {x: 60.0, y: 140.0, speed: 6.0}
    - {x: 10.0, y: 80.0, speed: 5.0}
    - {x: 30.0, y: 30.0, speed: 6.0}
    - {x: 180.0, y: 75.5, speed: 5.0}
terrain:
  height: 0.0
  cell: 0.5
  surface: terrain
  waves:
    - {amplitude: 0.6, wavelength: 45.0, direction_deg: 20.0, phase_deg: 0.0}
    - {amplitude: 0.3, wavelength: 18.0, direction_deg: 110.0, phase_deg: 60.0}
    - {amplitude: 0.1, wavelength: 7.0, direction_deg: 65.0, phase_deg: 10.0}
  slopes:
    - {direction_deg: 45.0, start: 40.0, length: 120.0, gradient: 0.04}
objects:
  trees:
    - {x: 60.0, y: 20.0, height: 9.0, crown_radius: 3.0}
    - {x: 170.0, y: 110.0, height: 8.0, crown_radius: 3.0}
  scatter:
    - {kind: bush, count: 600, x0: -60.0, y0: -60.0, x1: 250.0, y1: 210.0,
       min_path_distance: 3.0, size_min: 0.4, size_max: 1.5}
    - {kind: tree, count: 60, x0: -60.0, y0: -60.0, x1: 250.0, y1: 210.0,
       min_path_distance: 6.0, size_min: 1.5, size_max: 3.5}
gps:
  origin: {lat: 40.3431, lon: -74.6551, alt: 30.0}
  rate: 10.0
  sigma_horizontal: 0.015
  sigma_vertical: 0.03
  float_sigma_horizontal: 0.3
  float_sigma_vertical: 0.5
  clock_offset: 0.0
  float_stretches:
    - {start: 30.0, end: 38.0}
    - {start: 70.0, end: 75.0}
  lost_stretches:
    - {start: 55.0, end: 58.0}
