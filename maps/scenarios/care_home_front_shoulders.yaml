# Reversed contact (finding 3): the person stands in front of the robot and pushes its front
# shoulders; the base drives reversed (yaw pi: its back leads along +x).
version: 1
name: care_home_front_shoulders
map: ../aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 3.14159}
mode: assisted
route:
  - {x: -18.0, y: -70.2}
goal_tolerance: 0.5
duration: 90
seed: 9
user: {profile: steady, contact: front_shoulders}
expect: {success: true, collisions: 0}
