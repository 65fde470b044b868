# Follow mode among passers-by (issue 9): UCY zara01 pedestrian 43 (14.7 m) slowed 6.75 times
# (0.19-0.25 m/s) down the care home's north hall, with the 8 people of the recording who come
# within 3 m of them, at the same pace. Placed so that every sample of the walk has >= 0.6 m
# clearance in the map and no passer-by's disc enters a wall. The robot starts 0.4 m ahead of
# and 0.9 m left of the person, facing the walk; the person is in the blind rear wedge, so the
# therapist's designation (the external observation of the first 1.5 s) picks them.
# The walks are slowed to a crutch user's 0.2-0.25 m/s: the trial's speed limit is 0.35 m/s,
# and a follower needs that headroom to regain its place after giving way (at 0.3 m/s it
# catches up at only 0.05 m/s).
version: 1
name: follow_care_home_zara_crowd
map: ../aaf_care_home.yaml
start: {x: -3.68, y: 0.17, yaw: -1.603}
mode: follow
duration: 110
seed: 21
user:
  profile: crutch
  track:
    file: ../pedestrians/crowds_zara01.txt
    id: 43
    frame_dt: 0.04
    time_scale: 6.75
    transform: {x: 0.180, y: -14.089, yaw: 1.581}
crowd: {within_m: 3}
expect: {collisions: 0, success: true}
