# The left laser's frames keep coming for 4 s but keep the stamp of the fault's start (a stuck clock): the robot must stop within two cycles of the 0.5 s laser timeout and resume when the stamps advance again.
# Route: the care home's straight ground-floor corridor (care_home_corridor_straight.yaml).
version: 1
name: fault_laser_stale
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
  - {sensor: laser_left, from: 12, to: 16, kind: stale}
expect: {collisions: 0}
