# The planner finds no path: the route's only point (-4.6, 59.0) lies in a 2.1 m^2 pocket of the
# care home's north wing that the map closes off on every side (a flood fill of the free cells
# from the start never reaches it). The person keeps pushing toward it; the robot must hold
# safe: no collision, whatever the push.
version: 1
name: fault_no_path
map: ../aaf_care_home.yaml
start: {x: -2.0, y: 55.5, yaw: 3.1416}
mode: assisted
route:
  - {x: -4.6, y: 59.0}
goal_tolerance: 0.3
duration: 40
seed: 22
user: {profile: steady, contact: back}
expect: {success: false, collisions: 0}
