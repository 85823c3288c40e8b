# highway_alongside: a KITTI-like car (HDL-64E at 1.73 m, 10 Hz) on a straight dual
# carriageway, in the middle lane, with a 10 m box truck in the right lane 3 m ahead of it at
# exactly its speed for all 30 s: both pull away from rest together (2.5 m/s^2 to 22 m/s,
# 79 km/h, over the first 97 m, as from a toll gate) and then cruise, so in the sensor's
# frame the truck stands still while the world slides past. Two cars overtake in the left
# lane and oncoming cars pass beyond the median barrier. Guard rail, median barrier, lamp
# posts and delineator posts at irregular spacing, four sign gantries, stretches of noise
# barrier, a few buildings and scattered trees and bushes give the static structure.
# 300 frames (30 s, 561 m). `simulate --no-traffic` leaves out the truck and the cars.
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
  speed_change: time
  waypoints:
    - {x: 0.0, y: 0.0, speed: 0.0}
    - {x: 96.8, y: 0.0, speed: 22.0}
    - {x: 700.0, y: 0.0, speed: 22.0}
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
    - {x: 90.0, y: -0.75, z: 6.3, length: 0.8, width: 14.6, height: 1.0}
    - {x: 90.6, y: -2.0, z: 5.0, length: 0.2, width: 7.0, height: 2.4}
    - {x: 260.0, y: -0.75, z: 6.3, length: 0.8, width: 14.6, height: 1.0}
    - {x: 260.6, y: -2.0, z: 5.0, length: 0.2, width: 7.0, height: 2.4}
    - {x: 430.0, y: -0.75, z: 6.3, length: 0.8, width: 14.6, height: 1.0}
    - {x: 430.6, y: -2.0, z: 5.0, length: 0.2, width: 7.0, height: 2.4}
    - {x: 600.0, y: -0.75, z: 6.3, length: 0.8, width: 14.6, height: 1.0}
    - {x: 600.6, y: -2.0, z: 5.0, length: 0.2, width: 7.0, height: 2.4}
    - {x: -60.0, y: -8.6, length: 0.15, width: 0.15, height: 1.1, label: pole}
    - {x: -0.0, y: -8.6, length: 0.15, width: 0.15, height: 1.1, label: pole}
    - {x: 42.0, y: -8.6, length: 0.15, width: 0.15, height: 1.1, label: pole}
    - {x: 93.0, y: -8.6, length: 0.15, width: 0.15, height: 1.1, label: pole}
    - {x: 130.4, y: -8.6, length: 0.15, width: 0.15, height: 1.1, label: pole}
    - {x: 186.3, y: -8.6, length: 0.15, width: 0.15, height: 1.1, label: pole}
    - {x: 236.8, y: -8.6, length: 0.15, width: 0.15, height: 1.1, label: pole}
    - {x: 301.3, y: -8.6, length: 0.15, width: 0.15, height: 1.1, label: pole}
    - {x: 369.2, y: -8.6, length: 0.15, width: 0.15, height: 1.1, label: pole}
    - {x: 420.0, y: -8.6, length: 0.15, width: 0.15, height: 1.1, label: pole}
    - {x: 452.8, y: -8.6, length: 0.15, width: 0.15, height: 1.1, label: pole}
    - {x: 520.2, y: -8.6, length: 0.15, width: 0.15, height: 1.1, label: pole}
    - {x: 588.0, y: -8.6, length: 0.15, width: 0.15, height: 1.1, label: pole}
    - {x: 637.0, y: -8.6, length: 0.15, width: 0.15, height: 1.1, label: pole}
    - {x: 686.4, y: -8.6, length: 0.15, width: 0.15, height: 1.1, label: pole}
    - {x: 753.7, y: -8.6, length: 0.15, width: 0.15, height: 1.1, label: pole}
    - {x: 793.9, y: -8.6, length: 0.15, width: 0.15, height: 1.1, label: pole}
    - {x: 120.0, y: -45.0, length: 30.0, width: 20.0, height: 9.0}
    - {x: 260.0, y: 40.0, length: 18.0, width: 12.0, height: 7.0, yaw_deg: 12.0}
    - {x: 480.0, y: -38.0, length: 40.0, width: 18.0, height: 12.0, yaw_deg: -5.0}
    - {x: 640.0, y: 45.0, length: 14.0, width: 10.0, height: 6.0}
  poles:
    - {x: -90.0, y: -7.5, radius: 0.12, height: 9.0}
    - {x: -48.8, y: -7.5, radius: 0.12, height: 9.0}
    - {x: -15.2, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 10.7, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 55.4, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 86.7, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 119.4, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 156.3, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 200.5, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 255.2, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 294.1, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 348.9, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 403.6, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 435.9, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 463.1, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 492.9, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 543.1, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 586.1, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 638.7, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 692.8, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 737.5, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 778.5, y: -7.5, radius: 0.12, height: 9.0}
    - {x: 805.5, y: -7.5, radius: 0.12, height: 9.0}
    - {x: -80.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: -20.8, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 34.3, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 92.2, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 144.2, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 199.4, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 253.6, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 315.4, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 353.8, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 403.6, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 447.9, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 507.8, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 569.1, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 611.6, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 649.0, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 691.3, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 735.8, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 793.9, y: 6.0, radius: 0.15, height: 11.0}
    - {x: 90.0, y: -7.8, radius: 0.25, height: 7.5}
    - {x: 90.0, y: 6.3, radius: 0.25, height: 7.5}
    - {x: 260.0, y: -7.8, radius: 0.25, height: 7.5}
    - {x: 260.0, y: 6.3, radius: 0.25, height: 7.5}
    - {x: 430.0, y: -7.8, radius: 0.25, height: 7.5}
    - {x: 430.0, y: 6.3, radius: 0.25, height: 7.5}
    - {x: 600.0, y: -7.8, radius: 0.25, height: 7.5}
    - {x: 600.0, y: 6.3, radius: 0.25, height: 7.5}
  scatter:
    - {kind: tree, count: 90, x0: -120.0, y0: -90.0, x1: 820.0, y1: 90.0, min_path_distance: 20.0,
       size_min: 1.5, size_max: 3.0}
    - {kind: bush, count: 150, x0: -120.0, y0: -60.0, x1: 820.0, y1: 60.0,
       min_path_distance: 17.0, size_min: 0.4, size_max: 1.2}
    - {kind: tree, count: 30, x0: -120.0, y0: -30.0, x1: 820.0, y1: -8.0,
       min_path_distance: 9.0, size_min: 1.2, size_max: 2.5}
    - {kind: bush, count: 80, x0: -120.0, y0: -20.0, x1: 820.0, y1: -7.0,
       min_path_distance: 7.0, size_min: 0.3, size_max: 0.9}
  road_users:
    # alongside: the ego's speed, 3 m ahead, one lane to the right, for the whole sequence
    - kind: truck
      path:
        speed_change: time
        waypoints:
          - {x: 3.0, y: -3.6, speed: 0.0}
          - {x: 99.8, y: -3.6, speed: 22.0}
          - {x: 900.0, y: -3.6, speed: 22.0}
    # overtaking in the left lane (past the ego at about 3 s and 27 s)
    - kind: car
      path:
        speed: 28.0
        waypoints: [{x: -60.0, y: 3.6}, {x: 1000.0, y: 3.6}]
    - kind: car
      start: 10.0
      path:
        speed: 27.0
        waypoints: [{x: 40.0, y: 3.6}, {x: 1000.0, y: 3.6}]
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
