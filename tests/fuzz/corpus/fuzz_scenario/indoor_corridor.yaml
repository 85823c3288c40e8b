# indoor_corridor: a VLP-16 pitched forward by 10 degrees on a small robot drives down a
# 42 m corridor (2.6 m wide, 2.7 m ceiling) into a lobby (16 m x 20 m, 4.5 m ceiling) with
# four tables, and loops around the tables (85 m, 855 frames). The low ceiling and the
# table tops are where LeGO-LOAM's ground rule labels non-ground as ground.
# GPS does not work indoors; the log is written anyway (all RTK fixed) so every scenario
# has the same folder layout, and it is the exact antenna path plus noise.
name: indoor_corridor
seed: 21
world_seed: 5
frames: 0
start_time: "2024-05-03 14:00:00"
sensor:
  model: vlp16
  noise_sigma: 0.02
  dropout: 0.005
  min_range: 0.5
  max_range: 100.0
  mount: {x: 0.2, y: 0.0, z: 0.6, roll: 0.0, pitch: 10.0, yaw: 0.0}
  lever_arm: {x: 0.0, y: 0.0, z: 0.8}
vehicle: {wheelbase: 0.5, track: 0.4}
path:
  speed: 1.0
  turn_radius: 1.5
  waypoints:
    - {x: 0.0, y: 0.0}
    - {x: 50.0, y: 0.0}
    - {x: 50.0, y: 8.0}
    - {x: 43.0, y: 8.0}
    - {x: 43.0, y: -8.0}
    - {x: 50.0, y: -8.0}
terrain:
  height: 0.0
  surface: floor
objects:
  walls:
    # corridor
    - {x0: -2.0, y0: 1.3, x1: 40.0, y1: 1.3, height: 2.7}
    - {x0: -2.0, y0: -1.3, x1: 40.0, y1: -1.3, height: 2.7}
    - {x0: -2.0, y0: -1.3, x1: -2.0, y1: 1.3, height: 2.7}
    # lobby, open to the corridor at x = 40
    - {x0: 40.0, y0: 1.3, x1: 40.0, y1: 10.0, height: 4.5}
    - {x0: 40.0, y0: -10.0, x1: 40.0, y1: -1.3, height: 4.5}
    - {x0: 40.0, y0: 10.0, x1: 56.0, y1: 10.0, height: 4.5}
    - {x0: 40.0, y0: -10.0, x1: 56.0, y1: -10.0, height: 4.5}
    - {x0: 56.0, y0: -10.0, x1: 56.0, y1: 10.0, height: 4.5}
  ceilings:
    - {x0: -2.0, y0: -1.3, x1: 40.0, y1: 1.3, z: 2.7, thickness: 0.2}
    - {x0: 40.0, y0: -10.0, x1: 56.0, y1: 10.0, z: 4.5, thickness: 0.2}
  tables:
    - {x: 47.0, y: 4.0, length: 1.6, width: 0.8, height: 0.75}
    - {x: 47.0, y: -4.0, length: 1.6, width: 0.8, height: 0.75}
    - {x: 53.0, y: 4.0, length: 1.6, width: 0.8, height: 0.75}
    - {x: 53.0, y: -4.0, length: 1.6, width: 0.8, height: 0.75}
  boxes:
    # a reception desk and a cabinet in the lobby
    - {x: 54.5, y: 0.0, length: 1.0, width: 3.0, height: 1.1, label: table}
    - {x: 41.0, y: 7.0, length: 0.6, width: 2.0, height: 1.8, label: building}
gps:
  origin: {lat: 51.4545, lon: -2.5879, alt: 60.0}
  rate: 10.0
