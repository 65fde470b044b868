# The walk the ros_ tests replay through the node: 6 m of the care home's straight corridor
# (care_home_corridor_straight.yaml), a steady walker pushing the back.
version: 1
name: replay_corridor
map: ../../../maps/aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 0.0}
mode: assisted
route:
  - {x: -24.0, y: -70.2}
goal_tolerance: 0.5
duration: 40
seed: 3
user: {profile: steady, contact: back}
expect: {success: true, collisions: 0}
