# Reversed driving where no laser sees (issue 22, class 1): the person pushes the front
# shoulders, so the base drives with its back leading (yaw pi, along +x), and a box that is not
# in the robot's map stands on the route behind it. Pepper's rear wedge (about 131-229 deg) has
# only the back sonar: the side lasers never see the box before the shell reaches it. The
# robot must stop short of it and say why (blind_way_blocked), without touching it;
# tests/reliability/test_blind_lead.cpp checks it, and that it touched the box without the
# blind-lead limit.
version: 1
name: care_home_front_shoulders_box_behind
map: ../aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 3.14159}
mode: assisted
route:
  - {x: -18.0, y: -70.2}
goal_tolerance: 0.5
duration: 90
seed: 9
user: {profile: steady, contact: front_shoulders}
obstacles:
  - {type: box, x: -25.0, y: -70.2, yaw: 0.0, size_x: 0.5, size_y: 0.6}
expect: {collisions: 0}
