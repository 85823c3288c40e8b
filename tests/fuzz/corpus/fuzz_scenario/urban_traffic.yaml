# urban_traffic: a KITTI-like car (HDL-64E at 1.73 m, 10 Hz) drives 85 m east along a city
# street and stops for 10 s at a red light. A car queues ahead of it, braking and starting
# with it (it leaves 1 s earlier); a cyclist rides up on its right and waits beside that car;
# during the stop a truck and two cars cross on the side street and a pedestrian crosses in
# front; an oncoming car waits at the far stop line and drives past after the light turns
# green; pedestrians walk the sidewalks. Parked cars and a parked truck line the kerbs.
# Full length: 267 frames (26.6 s, 85 m). `simulate --no-traffic` (or traffic: false) leaves
# out every road user that is not parked, on the same scene.
# Lanes (y): parking -3.6, ego 0 (eastbound), oncoming 3.5, parking 6.2; sidewalks |y| > 7.5.
# Side street along y centred on x = 56: southbound lane x = 53, northbound x = 59.
name: urban_traffic
seed: 24
world_seed: 24
frames: 0
start_time: "2024-06-03 08:15:00"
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
  speed: 8.0
  turn_radius: 0.0
  speed_change: time
  waypoints:
    - {x: 0.0, y: 0.0, speed: 8.0}
    - {x: 15.0, y: 0.0, speed: 8.0}
    - {x: 38.0, y: 0.0, speed: 0.0, wait: 10.0}
    - {x: 63.0, y: 0.0, speed: 8.0}
    - {x: 85.0, y: 0.0, speed: 8.0}
terrain:
  height: 0.0
  cell: 0.5
  surface: road
  road_width: 15.0
  sidewalk_width: 3.0
objects:
  boxes:
    - {x: -20.0, y: -17.0, length: 36.0, width: 12.0, height: 12.0}
    - {x: 22.0, y: -17.5, length: 40.0, width: 13.0, height: 18.0}
    - {x: 88.0, y: -17.0, length: 40.0, width: 12.0, height: 14.0}
    - {x: 128.0, y: -17.0, length: 34.0, width: 12.0, height: 9.0}
    - {x: -18.0, y: 17.0, length: 38.0, width: 12.0, height: 15.0}
    - {x: 24.0, y: 17.5, length: 40.0, width: 13.0, height: 10.0}
    - {x: 84.0, y: 17.0, length: 34.0, width: 12.0, height: 20.0}
    - {x: 120.0, y: 17.0, length: 30.0, width: 12.0, height: 12.0}
    - {x: 40.0, y: -48.0, length: 12.0, width: 30.0, height: 16.0}
    - {x: 72.0, y: -50.0, length: 12.0, width: 30.0, height: 11.0}
    - {x: 40.0, y: 50.0, length: 12.0, width: 30.0, height: 9.0}
    - {x: 72.0, y: 48.0, length: 12.0, width: 30.0, height: 14.0}
  trees:
    - {x: -5.0, y: -9.5, height: 7.0, crown_radius: 2.0}
    - {x: 12.0, y: -9.5, height: 6.5, crown_radius: 1.8}
    - {x: 30.0, y: -9.5, height: 7.5, crown_radius: 2.2}
    - {x: 78.0, y: -9.5, height: 6.0, crown_radius: 1.7}
    - {x: 100.0, y: -9.5, height: 7.0, crown_radius: 2.0}
    - {x: 3.0, y: 9.5, height: 6.5, crown_radius: 1.9}
    - {x: 22.0, y: 9.5, height: 7.0, crown_radius: 2.0}
    - {x: 40.0, y: 9.5, height: 6.0, crown_radius: 1.6}
    - {x: 90.0, y: 9.5, height: 7.5, crown_radius: 2.1}
  poles:
    - {x: 5.0, y: -8.3, radius: 0.12, height: 7.0}
    - {x: 35.0, y: -8.3, radius: 0.12, height: 7.0}
    - {x: 47.5, y: -8.3, radius: 0.15, height: 4.5}
    - {x: 64.5, y: 8.3, radius: 0.15, height: 4.5}
    - {x: 85.0, y: -8.3, radius: 0.12, height: 7.0}
    - {x: 15.0, y: 8.3, radius: 0.12, height: 7.0}
    - {x: 45.0, y: 8.3, radius: 0.12, height: 7.0}
    - {x: 95.0, y: 8.3, radius: 0.12, height: 7.0}
  road_users:
    # parked: static classes (10 car, 18 truck)
    - {kind: car, parked: true, path: {waypoints: [{x: -12.0, y: -3.6}, {x: -11.0, y: -3.6}]}}
    - {kind: car, parked: true, path: {waypoints: [{x: 2.0, y: -3.6}, {x: 3.0, y: -3.6}]}}
    - {kind: car, parked: true, path: {waypoints: [{x: 8.5, y: -3.6}, {x: 9.5, y: -3.6}]}}
    - {kind: car, parked: true, path: {waypoints: [{x: 27.0, y: -3.6}, {x: 28.0, y: -3.6}]}}
    - {kind: car, parked: true, path: {waypoints: [{x: 74.0, y: -3.6}, {x: 75.0, y: -3.6}]}}
    - {kind: car, parked: true, path: {waypoints: [{x: 92.0, y: -3.6}, {x: 93.0, y: -3.6}]}}
    - {kind: car, parked: true, path: {waypoints: [{x: 18.0, y: 6.2}, {x: 17.0, y: 6.2}]}}
    - {kind: truck, parked: true, path: {waypoints: [{x: 32.0, y: 6.2}, {x: 31.0, y: 6.2}]}}
    - {kind: car, parked: true, path: {waypoints: [{x: 80.0, y: 6.2}, {x: 79.0, y: 6.2}]}}
    # queueing ahead: the ego's speed profile 8 m ahead; leaves the light 1 s before it
    - kind: car
      path:
        speed_change: time
        waypoints:
          - {x: 8.0, y: 0.0, speed: 8.0}
          - {x: 23.0, y: 0.0, speed: 8.0}
          - {x: 46.0, y: 0.0, speed: 0.0, wait: 9.0}
          - {x: 71.0, y: 0.0, speed: 8.0}
          - {x: 160.0, y: 0.0, speed: 8.0}
    # a cyclist catches up on the ego's right while it waits, stops beside the queued car
    - kind: cyclist
      path:
        speed_change: time
        waypoints:
          - {x: -10.0, y: -2.0, speed: 4.5}
          - {x: 38.0, y: -2.0, speed: 4.5}
          - {x: 47.0, y: -2.0, speed: 0.0, wait: 2.0}
          - {x: 75.0, y: -2.0, speed: 4.5}
          - {x: 160.0, y: -2.0, speed: 4.5}
    # an oncoming car already past the light, and one waiting at the far stop line
    - kind: car
      path:
        speed: 9.0
        waypoints: [{x: 40.0, y: 3.5}, {x: -100.0, y: 3.5}]
    - kind: car
      path:
        speed_change: time
        waypoints:
          - {x: 66.0, y: 3.5, speed: 0.0, wait: 16.6}
          - {x: 40.0, y: 3.5, speed: 9.0}
          - {x: -100.0, y: 3.5, speed: 9.0}
    # cross traffic on the side street while the ego waits (y = 0 at t = 11, 13, 14.5 s)
    - kind: truck
      start: 4.0
      path:
        speed: 10.0
        waypoints: [{x: 59.0, y: -70.0}, {x: 59.0, y: 90.0}]
    - kind: car
      start: 6.64
      path:
        speed: 11.0
        waypoints: [{x: 53.0, y: 70.0}, {x: 53.0, y: -90.0}]
    - kind: car
      start: 7.5
      path:
        speed: 10.0
        waypoints: [{x: 59.0, y: -70.0}, {x: 59.0, y: 90.0}]
    # pedestrians: one crossing in front during the red light, two on the sidewalks
    - kind: pedestrian
      start: 6.0
      path:
        speed: 1.3
        waypoints: [{x: 50.0, y: -9.0}, {x: 50.0, y: 9.0}, {x: 30.0, y: 9.0}]
    - kind: pedestrian
      path:
        speed: 1.4
        waypoints: [{x: 10.0, y: -9.0}, {x: 120.0, y: -9.0}]
    - kind: pedestrian
      path:
        speed: 1.2
        waypoints: [{x: 60.0, y: 8.8}, {x: -40.0, y: 8.8}]
gps:
  origin: {lat: 49.0111, lon: 8.4158, alt: 160.0}
  rate: 10.0
