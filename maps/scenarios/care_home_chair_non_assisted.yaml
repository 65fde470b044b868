# The same chair with the study's non-assisted loop (the robot complies with the push and
# nothing else): the push drives it into the chair and it cannot finish. The benchmark must
# show that.
version: 1
name: care_home_chair_non_assisted
map: ../aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 0.0}
mode: non_assisted
route:
  - {x: -16.0, y: -70.2}
goal_tolerance: 0.5
duration: 80
seed: 3
user: {profile: steady, contact: back}
obstacles:
  - {type: box, x: -23.0, y: -70.0, yaw: 0.3, size_x: 0.45, size_y: 0.45}
expect: {success: false}
