# A fatiguing walker (push and speed fade, rests) along 14 m of corridor.
version: 1
name: care_home_fatigue
map: ../aaf_care_home.yaml
start: {x: -32.0, y: -70.2, yaw: 0.0}
mode: assisted
route:
  - {x: -18.0, y: -70.2}
goal_tolerance: 0.5
duration: 120
seed: 5
user: {profile: fatigue, contact: back}
expect: {collisions: 0}
