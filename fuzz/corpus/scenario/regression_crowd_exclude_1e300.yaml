version: 1
name: follow_care_home_zara_crowd
map: ../aaf_care_home.yaml
start: {x: -4.32, y: -17.98, yaw: 1.538}
mode: follow
duration: 75
seed: 21
user:
  profile: crutch
  track:
    file: ../pedestrians/crowds_zara01.txt
    id: 85
    frame_dt: 0.04
    time_scale: 3.0
    transform: {x: -0.530, y: -18.796, yaw: 1.556}
crowd:
  within_m: 3
  exclude: [76, 1e300]
expect: {collisions: 0, success: true}
