# Stop behaviour (after Nav2's collision-monitor bag test, with stricter gates): a person comes
# out of the side opening of the care home's south corridor (x -19.05 .. -17.40 on its north
# wall), steps into the robot's path about a metre ahead of it, stands there for 6 s, then walks
# back into the opening, leaving the corridor clear. tests/reliability/test_stop_behaviour.cpp
# times the stop, the hold and the resumption from the run's records.
version: 1
name: stop_person_steps_in
map: ../aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 0.0}
mode: assisted
route:
  - {x: -12.0, y: -70.2}
goal_tolerance: 0.5
duration: 110
seed: 5
user: {profile: steady, contact: back}
obstacles:
  - {type: moving, radius: 0.25, waypoints: [{x: -18.2, y: -67.6, t: 0}, {x: -18.2, y: -67.6, t: 45.0},
                                             {x: -18.2, y: -70.2, t: 47.0}, {x: -18.2, y: -70.2, t: 53.0},
                                             {x: -18.2, y: -67.6, t: 55.0}]}
expect: {collisions: 0}
