# Follow mode among passers-by (issue 9): ETH hotel pedestrian 71 (13.1 m) slowed 7 times
# (about 0.22 m/s) up the care home's north hall (x -4.5 .. -3.7, y -16.7 .. -3.7), with the 9
# people of the recording who come within 3 m of them, at the same pace (all stay clear of this
# building's walls). Every sample of the walk has >= 0.6 m clearance in the map. The robot
# starts 0.4 m ahead of and 0.9 m left of the person, facing the walk; that side path (0.9 m
# left of every sample) has >= 0.5 m clearance too.
# The walks are slowed to a crutch user's 0.2-0.25 m/s: the trial's speed limit is 0.35 m/s,
# and a follower needs that headroom to regain its place after giving way (at 0.3 m/s it
# catches up at only 0.05 m/s).
version: 1
name: follow_care_home_hotel_crowd
map: ../aaf_care_home.yaml
start: {x: -5.36, y: -16.27, yaw: 1.544}
mode: follow
duration: 110
seed: 25
user:
  profile: crutch
  track:
    file: ../pedestrians/biwi_hotel.txt
    id: 71
    frame_dt: 0.04
    time_scale: 7.0
    transform: {x: -1.757, y: -13.469, yaw: 3.126}
crowd: {within_m: 3}
expect: {collisions: 0, success: true}
