# The front sonar reports spurious echoes (0.1-2 m, returns that are not there) for 35 s: the robot may slow or hold for them, never collide.
# Route: the care home's straight ground-floor corridor (care_home_corridor_straight.yaml).
version: 1
name: fault_sonar_ghost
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
  - {sensor: sonar_front, from: 5, to: 40, kind: ghost}
expect: {collisions: 0}
