# Every field of the scenario contract (docs/scenarios.md v1), on the real G4S office map.
version: 1
name: g4s_every_field
map: ../../../../maps/g4s_office.yaml
start: {x: 12.73, y: 20.48, yaw: 0.0}
mode: assisted
route:
  - {x: 13.5, y: 20.48}
  - {x: 13.5, y: 21.0}
goal_tolerance: 0.4
duration: 60
seed: 7
user:
  profile: tremor
  force_scale: 1.5
  speed: 0.25
  contact: front_shoulders
obstacles:
  - {type: box, x: 13.0, y: 20.6, yaw: 0.3, size_x: 0.5, size_y: 0.4}
  - {type: cylinder, x: 13.2, y: 20.2, radius: 0.2}
  - {type: moving, radius: 0.25, waypoints: [{x: 14, y: 20.5, t: 0}, {x: 12, y: 20.5, t: 10}]}
limits: {max_speed: 0.3, max_accel: 0.25}
faults:
  - {sensor: laser_front, from: 20, to: 25, kind: dropout}
  - {sensor: sonar_front, from: 30, to: 40, kind: ghost}
expect:
  success: true
  collisions: 0
