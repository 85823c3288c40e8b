# highway_alongside: a KITTI-like car (HDL-64E at 1.73 m, 10 Hz) drives 660 m east at 22 m/s
# (79 km/h) in the middle lane of a straight dual carriageway, with a 10 m box truck in the
# right lane at exactly its speed, 3 m ahead of it, for all 30 s: in the sensor's frame the
# truck stands still while the world slides past. Two cars overtake in the left lane and
# oncoming cars pass beyond the median barrier. Guard rail, median barrier, lamp posts,
# stretches of noise barrier, a few buildings and scattered trees give the static structure.
# 300 frames (30 s, 660 m). `simulate --no-traffic` leaves out the truck and the cars.
# Lanes (y): truck -3.6, ego 0, overtaking 3.6, median barrier 6.0, oncoming 9.5 and 13.1.
name: highway_alongside
seed: 30
world_seed: 30
frames: 300
start_time: "2024-06-04 14:00:00"
sensor:
  model: hdl64e
  noise_sigma: 0.02
  dropout: 0.005
  min_range: 2.5
  max_range: 100.0
  mount: {x: 0.0, y: 0.0, z: 1.73, roll: 0.0, pitch: 0.0, yaw: 0.0}
  lever_arm: {x: -0.3, y: 0.0, z: 1.6}
vehicle: {wheelbase: 2.7, track: 1.6}
path:
  speed: 22.0
  turn_radius: 0.0
  waypoints:
    - {x: 0.0, y: 0.0}
    - {x: 700.0, y: 0.0}
terrain:
  height: 0.0
  cell: 0.5
  surface: terrain
  road_width: 32.0
  sidewalk_width: 0.0
objects:
  walls:
    - {x0: -120.0, y0: -6.0, x1: 820.0, y1: -6.0, height: 0.8, thickness: 0.3}
    - {x0: -120.0, y0: 6.0, x1: 820.0, y1: 6.0, height: 0.9, thickness: 0.5}
    - {x0: 40.0, y0: -12.0, x1: 190.0, y1: -12.0, height: 4.0, thickness: 0.3}
    - {x0: 310.0, y0: -12.5, x1: 420.0, y1: -12.5, height: 3.5, thickness: 0.3}
    - {x0: 560.0, y0: -12.0, x1: 720.0, y1: -12.0, height: 4.5, thickness: 0.3}
    - {x0: 230.0, y0: 19.0, x1: 330.0, y1: 19.0, height: 3.0, thickness: 0.3}
  boxes:
    - {x: 120.0, y: -45.0, length: 30.0, width: 20.0, height: 9.0}
    - {x: 260.0, y: 40.0, length: 18.0, width: 12.0, height: 7.0, yaw_deg: 12.0}
    - {x: 480.0, y: -38.0, length: 40.0, width: 18.0, height: 12.0, yaw_deg: -5.0}
    - {x: 640.0, y: 45.0, length: 14.0, width: 10.0, height: 6.0}
  poles:
    - {x: -80.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: -40.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 0.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 40.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 80.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 120.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 160.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 200.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 240.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 280.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 320.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 360.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 400.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 440.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 480.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 520.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 560.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 600.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 640.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 680.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 720.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 760.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 800.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 840.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: -70.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: -20.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 30.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 80.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 130.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 180.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 230.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 280.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 330.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 380.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 430.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 480.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 530.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 580.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 630.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 680.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 730.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 780.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 830.0, y: 6.0, radius: 0.15, height: 11.0}
  scatter:
    - {kind: tree, count: 90, x0: -120.0, y0: -90.0, x1: 820.0, y1: 90.0, min_path_distance: 20.0,
       size_min: 1.5, size_max: 3.0}
    - {kind: bush, count: 150, x0: -120.0, y0: -60.0, x1: 820.0, y1: 60.0,
       min_path_distance: 17.0, size_min: 0.4, size_max: 1.2}
  road_users:
    # alongside: the ego's speed, 3 m ahead, one lane to the right, for the whole sequence
    - kind: truck
      path:
        speed: 22.0
        waypoints: [{x: 3.0, y: -3.6}, {x: 900.0, y: -3.6}]
    # overtaking in the left lane (past the ego at about 10 s and 22 s)
    - kind: car
      path:
        speed: 28.0
        waypoints: [{x: -60.0, y: 3.6}, {x: 1000.0, y: 3.6}]
    - kind: car
      start: 10.0
      path:
        speed: 27.0
        waypoints: [{x: -70.0, y: 3.6}, {x: 1000.0, y: 3.6}]
    # oncoming, beyond the median barrier
    - kind: car
      start: 0.0
      path:
        speed: 24.0
        waypoints: [{x: 800.0, y: 9.5}, {x: -200.0, y: 9.5}]
    - kind: car
      start: 3.5
      path:
        speed: 27.0
        waypoints: [{x: 800.0, y: 13.1}, {x: -200.0, y: 13.1}]
    - kind: truck
      start: 8.0
      path:
        speed: 25.0
        waypoints: [{x: 800.0, y: 9.5}, {x: -200.0, y: 9.5}]
    - kind: car
      start: 12.5
      path:
        speed: 26.0
        waypoints: [{x: 800.0, y: 13.1}, {x: -200.0, y: 13.1}]
    - kind: car
      start: 17.0
      path:
        speed: 24.0
        waypoints: [{x: 800.0, y: 9.5}, {x: -200.0, y: 9.5}]
    - kind: car
      start: 21.5
      path:
        speed: 28.0
        waypoints: [{x: 800.0, y: 13.1}, {x: -200.0, y: 13.1}]
    - kind: car
      start: 26.0
      path:
        speed: 25.0
        waypoints: [{x: 800.0, y: 9.5}, {x: -200.0, y: 9.5}]
gps:
  origin: {lat: 48.95, lon: 8.35, alt: 140.0}
  rate: 10.0
