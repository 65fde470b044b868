# Follow mode, a passer-by who passes close (issue 22, class 4): in the care home's hall
# (x -15.6 .. -3, y 12.7 .. 16.2) the crutch user walks 9 m east along y = 13.6 with the robot
# ahead on their left (about y = 14.6); a pedestrian comes the other way at 1 m/s along
# y = 15.2, about 0.35 m from the footprint to their centre if the robot held its place, and
# never gives way. The robot must make room without crowding the person it follows: 0.5 m from
# the footprint to both people's centres.
version: 1
name: follow_care_home_close_passer_by
map: ../aaf_care_home.yaml
start: {x: -13.0, y: 13.6, yaw: 0.0}
mode: follow
route:
  - {x: -5.0, y: 13.6}
duration: 90
seed: 32
user: {profile: crutch, speed: 0.22}
obstacles:
  - {type: moving, radius: 0.25, waypoints: [{x: -3.5, y: 15.2, t: 15.0}, {x: -15.0, y: 15.2, t: 26.5}]}
expect: {collisions: 0, success: true}
