# Follow mode (finding 5): a crutch user's recorded walk (UCY zara01, pedestrian 5, 8.8 m) slowed
# 4.05 times (0.23 m/s) and placed along the care home's wide north hall (x = -3.5, y -15 .. -6.3).
# The robot starts 0.4 m ahead and 0.9 m to the person's left (away from a right-hand crutch).
# The walks are slowed to a crutch user's 0.2-0.25 m/s: the trial's speed limit is 0.35 m/s,
# and a follower needs that headroom to regain its place after giving way (at 0.3 m/s it
# catches up at only 0.05 m/s).
version: 1
name: care_home_follow_zara
map: ../aaf_care_home.yaml
start: {x: -4.4, y: -14.6, yaw: 1.5708}
mode: follow
goal_tolerance: 0.5
duration: 80
seed: 11
user:
  profile: crutch
  track:
    file: ../pedestrians/crowds_zara01.txt
    id: 5
    frame_dt: 0.04
    time_scale: 4.05
    transform: {x: -6.665, y: -5.76, yaw: -1.71}
expect: {collisions: 0}
