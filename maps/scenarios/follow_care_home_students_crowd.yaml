# Follow mode in a student crowd (issue 9): UCY univ (students001, 75 people at the busiest)
# pedestrian 196 (14.6 m) slowed 7.9 times (about 0.22 m/s) down the care home's north hall,
# with the people of the recording who come within 2.5 m of them, at the same pace (119, 122
# and 407 are left out: their recorded paths run through this building's walls). Every sample
# of the walk has >= 0.6 m clearance in the map, the robot's side path (0.9 m to the left of
# it) >= 0.5 m. The robot starts 0.4 m ahead of and 0.9 m left of the person, facing the walk.
# The walks are slowed to a crutch user's 0.2-0.25 m/s: the trial's speed limit is 0.35 m/s,
# and a follower needs that headroom to regain its place after giving way (at 0.3 m/s it
# catches up at only 0.05 m/s).
version: 1
name: follow_care_home_students_crowd
map: ../aaf_care_home.yaml
start: {x: -2.17, y: -5.71, yaw: -1.700}
mode: follow
duration: 100
seed: 26
user:
  profile: crutch
  track:
    file: ../pedestrians/students001.txt
    id: 196
    frame_dt: 0.04
    time_scale: 7.9
    transform: {x: -2.570, y: -19.347, yaw: 1.589}
crowd: {within_m: 2.5, exclude: [119, 122, 407]}
expect: {collisions: 0, success: true}
