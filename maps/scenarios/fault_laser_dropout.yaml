# A front laser stops sending frames for 4 s while the walker pushes down the corridor: the robot must stop within two cycles of the 0.5 s laser timeout and resume when frames return.
# Route: the care home's straight ground-floor corridor (care_home_corridor_straight.yaml).
version: 1
name: fault_laser_dropout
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
  - {sensor: laser_front, from: 10, to: 14, kind: dropout}
expect: {collisions: 0}
