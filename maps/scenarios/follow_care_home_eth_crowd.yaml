# Follow mode among passers-by (issue 9): ETH univ pedestrian 141 (17.6 m) up the care home's
# north hall (x -5.7 .. -3.8, y -6.4 .. 10.7). biwi_eth's 10-frame step is really 0.667 s
# (maps/SOURCES.md), so frame_dt is 0.0667 s; slowed 8.4 times that is about 0.22 m/s. The
# people of the recording within 3 m come along (138 and 140 are left out: their paths run
# through walls here). Every sample of the walk has >= 0.6 m clearance in the map, the robot's
# side path (0.9 m to the left) >= 0.5 m. The robot starts 0.4 m ahead of and 0.9 m left of the
# person, facing the walk.
# The walks are slowed to a crutch user's 0.2-0.25 m/s: the trial's speed limit is 0.35 m/s,
# and a follower needs that headroom to regain its place after giving way (at 0.3 m/s it
# catches up at only 0.05 m/s).
version: 1
name: follow_care_home_eth_crowd
map: ../aaf_care_home.yaml
start: {x: -6.39, y: -5.70, yaw: 1.148}
mode: follow
duration: 120
seed: 23
user:
  profile: crutch
  track:
    file: ../pedestrians/biwi_eth.txt
    id: 141
    frame_dt: 0.0667
    time_scale: 8.4
    transform: {x: 4.516, y: -0.123, yaw: 1.830}
crowd: {within_m: 3, exclude: [138, 140]}
expect: {collisions: 0, success: true}
