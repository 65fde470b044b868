# The hemiplegic patient of the study, who pushed the neck (finding 4): one-sided, weaker push.
version: 1
name: care_home_hemiplegic_neck
map: ../aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 0.0}
mode: assisted
route:
  - {x: -22.0, y: -70.2}
goal_tolerance: 0.5
duration: 120
seed: 7
user: {profile: hemiplegic, contact: neck}
expect: {collisions: 0}
