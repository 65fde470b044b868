# A heavy leaner pushing at twice the profile's force (issue 22, class 3): the push drives the knee
# to its torque limit. A saturated current is a strong push, not a broken sensor: the joint
# readings stay valid and the walk reaches its goal.
version: 1
name: care_home_strong_push
map: ../aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 0.0}
mode: assisted
route:
  - {x: -18.0, y: -70.2}
goal_tolerance: 0.5
duration: 100
seed: 22
user: {profile: heavy_leaner, contact: back, force_scale: 2.0}
expect: {collisions: 0, success: true}
