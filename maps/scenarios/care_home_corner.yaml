# The care home's ground-floor corridor (y = -70.2) into the long north corridor (x = -4.7):
# a right-angle left turn, steady walker pushing the back.
version: 1
name: care_home_corner
map: ../aaf_care_home.yaml
start: {x: -12.0, y: -70.2, yaw: 0.0}
mode: assisted
route:
  - {x: -4.7, y: -70.2}
  - {x: -4.7, y: -63.0}
goal_tolerance: 0.5
duration: 110
seed: 2
user: {profile: steady, contact: back}
expect: {success: true, collisions: 0}
