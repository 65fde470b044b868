# Follow mode, crutch walk (issue 9): along the care home's ground-floor corridor (y = -70.2)
# and round the right-angle left turn into the long north corridor (x = -4.7), 15.5 m at
# 0.22 m/s with the crutch profile's rests. The route keeps >= 0.8 m from the walls. The person
# starts 1 m behind the robot (the default), in its blind rear wedge: the therapist's
# designation picks them.
# The walks are slowed to a crutch user's 0.2-0.25 m/s: the trial's speed limit is 0.35 m/s,
# and a follower needs that headroom to regain its place after giving way (at 0.3 m/s it
# catches up at only 0.05 m/s).
version: 1
name: follow_care_home_corner_crutch
map: ../aaf_care_home.yaml
start: {x: -12.0, y: -70.2, yaw: 0.0}
mode: follow
route:
  - {x: -4.7, y: -70.2}
  - {x: -4.7, y: -63.0}
duration: 120
seed: 24
user: {profile: crutch, speed: 0.22}
expect: {collisions: 0, success: true}
