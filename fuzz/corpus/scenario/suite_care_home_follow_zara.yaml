# Follow mode (finding 5): a crutch user's recorded walk (UCY zara01, pedestrian 5, 8.8 m) slowed
# to a third (0.31 m/s) and placed along the care home's wide north hall (x = -3.5, y -15 .. -6.3).
# The robot starts 0.4 m ahead and 0.9 m to the person's left (away from a right-hand crutch).
version: 1
name: care_home_follow_zara
map: ../aaf_care_home.yaml
start: {x: -4.4, y: -14.6, yaw: 1.5708}
mode: follow
goal_tolerance: 0.5
duration: 60
seed: 11
user:
  profile: crutch
  track:
    file: ../pedestrians/crowds_zara01.txt
    id: 5
    frame_dt: 0.04
    time_scale: 3.0
    transform: {x: -6.665, y: -5.76, yaw: -1.71}
expect: {collisions: 0}
