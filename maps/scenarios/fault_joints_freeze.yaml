# The joint sensors freeze for 6 s (values stop changing, stamps advance): after safety.frozen_after_s = 2 s the robot must stop, and resume once the values move again.
# Route: the care home's straight ground-floor corridor (care_home_corridor_straight.yaml).
version: 1
name: fault_joints_freeze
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
  - {sensor: joints, from: 10, to: 16, kind: freeze}
expect: {collisions: 0}
