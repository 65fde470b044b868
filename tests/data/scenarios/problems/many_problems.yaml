# Six independent problems of form (line: key): 5 mode, 7 route[0].y, 9 duration,
# 10 user.profile, 12 obstacles[0].size_y, 15 seeed; validate must list all six.
version: 1
name: many_problems
mode: asisted
map: ../../../../maps/aaf_care_home.yaml
route: [{x: -16.0, y: .nan}]
start: {x: -30.0, y: -70.2, yaw: 0.0}
duration: -3
user: {profile: sprinter, contact: back}
obstacles:
  - {type: box, x: -23.0, y: -70.0, size_x: 0.45}
  - {type: cylinder, x: -20.0, y: -70.5, radius: 0.2}
expect: {success: true, collisions: 0}
seeed: 3
