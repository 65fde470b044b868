# Follow mode with passers-by (issue 9): UCY zara01 pedestrian 85 (14.7 m) slowed to a third
# (0.29 m/s) in the care home's north hall, with the 8 people of the recording who come within
# 3 m of them and stay out of this building's walls (the others are excluded), at the same pace.
# Placement: every sample of the walk has >= 0.6 m clearance in the map. The robot starts 0.4 m
# ahead and 0.9 m left of the person, facing the walk.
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
  exclude: [76, 78, 83, 84, 94, 95]
expect: {collisions: 0, success: true}
