# Follow mode among passers-by (issue 9): ETH hotel pedestrian 71 (13.1 m) slowed 5.2 times
# (about 0.3 m/s) through Willow Garage's open lab area, with the people of the recording who
# come within 3 m of them, at the same pace (72 and 81 are left out: their recorded paths run
# through this building's walls). Every sample of the walk has >= 0.6 m clearance in the map.
# The robot starts 0.4 m ahead of and 0.9 m left of the person, facing the walk.
version: 1
name: follow_willow_hotel_crowd
map: ../willow_garage.yaml
start: {x: 25.76, y: 5.76, yaw: 1.234}
mode: follow
duration: 80
seed: 22
user:
  profile: crutch
  track:
    file: ../pedestrians/biwi_hotel.txt
    id: 71
    frame_dt: 0.04
    time_scale: 5.2
    transform: {x: 30.043, y: 7.332, yaw: 2.815}
crowd: {within_m: 3, exclude: [72, 81]}
expect: {collisions: 0, success: true}
