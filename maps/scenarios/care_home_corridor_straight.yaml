# A straight 12 m stretch of the care home's ground-floor corridor (1.85 m wide, free along
# y = -70.2 from x = -34.5 to -4.2), a steady walker pushing the back.
version: 1
name: care_home_corridor_straight
map: ../aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 0.0}
mode: assisted
route:
  - {x: -18.0, y: -70.2}
goal_tolerance: 0.5
duration: 90
seed: 1
user: {profile: steady, contact: back}
expect: {success: true, collisions: 0}
