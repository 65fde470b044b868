# Follow mode, crutch walk (issue 9): along the care home's ground-floor corridor (y = -70.2)
# and round the right-angle left turn into the long north corridor (x = -4.7), 15.5 m at
# 0.28 m/s with the crutch profile's rests. The route keeps >= 0.8 m from the walls. The person
# starts 1 m behind the robot (the default), in its blind rear wedge: the therapist's
# designation picks them.
version: 1
name: follow_care_home_corner_crutch
map: ../aaf_care_home.yaml
start: {x: -12.0, y: -70.2, yaw: 0.0}
mode: follow
route:
  - {x: -4.7, y: -70.2}
  - {x: -4.7, y: -63.0}
duration: 90
seed: 24
user: {profile: crutch, speed: 0.28}
expect: {collisions: 0, success: true}
