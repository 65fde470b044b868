# A Parkinsonian walker: 4-6 Hz tremor on the push and freezing episodes.
version: 1
name: care_home_tremor
map: ../aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 0.0}
mode: assisted
route:
  - {x: -20.0, y: -70.2}
goal_tolerance: 0.5
duration: 120
seed: 6
user: {profile: tremor, contact: back}
expect: {collisions: 0}
