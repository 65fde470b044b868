# A chair left in the corridor, not in the robot's map, 0.2 m off the route's line: the walker
# pushes straight at it; the robot must lead around it (0.87 m free on its right).
version: 1
name: care_home_chair
map: ../aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 0.0}
mode: assisted
route:
  - {x: -16.0, y: -70.2}
goal_tolerance: 0.5
duration: 100
seed: 3
user: {profile: steady, contact: back}
obstacles:
  - {type: box, x: -23.0, y: -70.0, yaw: 0.3, size_x: 0.45, size_y: 0.45}
expect: {success: true, collisions: 0}
