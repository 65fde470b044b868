# Heavy range noise on all three lasers for 35 s: the walk must stay collision-free.
# Route: the care home's straight ground-floor corridor (care_home_corridor_straight.yaml).
version: 1
name: fault_range_noise
map: ../aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 0.0}
mode: assisted
route:
  - {x: -18.0, y: -70.2}
goal_tolerance: 0.5
duration: 60
seed: 21
user: {profile: steady, contact: back}
faults:
  - {sensor: laser_front, from: 5, to: 40, kind: noise}
  - {sensor: laser_left, from: 5, to: 40, kind: noise}
  - {sensor: laser_right, from: 5, to: 40, kind: noise}
expect: {collisions: 0}
