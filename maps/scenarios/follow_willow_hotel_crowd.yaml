# Follow mode among passers-by (issue 9): ETH hotel pedestrian 71 (13.1 m) slowed 7 times
# (about 0.22 m/s) through Willow Garage (x 29.5 .. 35, y 7.4 .. 19.2), with the people of the recording who
# come within 3 m of them, at the same pace (72 and 81 are left out: their recorded paths run
# through this building's walls). Every sample of the walk has >= 0.6 m clearance in the map.
# The robot starts 0.4 m ahead of and 0.9 m left of the person, facing the walk; that side path
# (0.9 m left of every sample) has >= 0.5 m clearance too.
# The walks are slowed to a crutch user's 0.2-0.25 m/s: the trial's speed limit is 0.35 m/s,
# and a follower needs that headroom to regain its place after giving way (at 0.3 m/s it
# catches up at only 0.05 m/s).
version: 1
name: follow_willow_hotel_crowd
map: ../willow_garage.yaml
start: {x: 35.63, y: 18.43, yaw: -2.002}
mode: follow
duration: 110
seed: 22
user:
  profile: crutch
  track:
    file: ../pedestrians/biwi_hotel.txt
    id: 71
    frame_dt: 0.04
    time_scale: 7.0
    transform: {x: 31.213, y: 17.273, yaw: -0.421}
crowd: {within_m: 3, exclude: [72, 81]}
expect: {collisions: 0, success: true}
