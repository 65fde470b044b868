# Follow mode among passers-by (issue 9): ETH univ pedestrian 141 (17.6 m) in the care home's
# reception area. biwi_eth's 10-frame step is really 0.667 s (maps/SOURCES.md), so frame_dt is
# 0.0667 s; slowed 6.2 times that is about 0.3 m/s. The people of the recording within 3 m come
# along (140 is left out: its path runs through a wall here). Every sample of the walk has
# >= 0.6 m clearance in the map. The robot starts 0.4 m ahead of and 0.9 m left of the person.
version: 1
name: follow_care_home_eth_crowd
map: ../aaf_care_home.yaml
start: {x: -2.80, y: -1.20, yaw: -1.878}
mode: follow
duration: 90
seed: 23
user:
  profile: crutch
  track:
    file: ../pedestrians/biwi_eth.txt
    id: 141
    frame_dt: 0.0667
    time_scale: 6.2
    transform: {x: -12.988, y: -7.996, yaw: -1.197}
crowd: {within_m: 3, exclude: [140]}
expect: {collisions: 0, success: true}
