# A walker who leans on the robot (the knee heats) and pushes hard.
version: 1
name: care_home_heavy_leaner
map: ../aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 0.0}
mode: assisted
route:
  - {x: -18.0, y: -70.2}
goal_tolerance: 0.5
duration: 100
seed: 8
user: {profile: heavy_leaner, contact: back}
expect: {collisions: 0}
