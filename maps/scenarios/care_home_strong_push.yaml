# A heavy leaner pushing at twice the profile's force on a long walk (issue 22, class 3): the push
# drives the knee to its torque limit. A saturated current is a strong push, not a broken sensor:
# the joint readings stay valid and the walk reaches its goal.
version: 1
name: care_home_strong_push
map: ../aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 0.0}
mode: assisted
route:
  - {x: -5.2, y: -69.9}
  - {x: -4.6, y: -68.4}
  - {x: -4.0, y: -54.5}
goal_tolerance: 0.5
duration: 320
seed: 22
user: {profile: heavy_leaner, contact: back, force_scale: 2.0}
expect: {collisions: 0, success: true}
