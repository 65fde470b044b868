# A pedestrian walks the corridor toward the robot at 0.8 m/s, 0.45 m right of the route's line:
# the robot must make room (the pedestrian does not).
version: 1
name: care_home_oncoming_pedestrian
map: ../aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 0.0}
mode: assisted
route:
  - {x: -18.0, y: -70.2}
goal_tolerance: 0.5
duration: 90
seed: 4
user: {profile: steady, contact: back}
obstacles:
  - {type: moving, radius: 0.25, waypoints: [{x: -12.0, y: -70.65, t: 0}, {x: -34.0, y: -70.65, t: 27.5}]}
expect: {collisions: 0}
