# A stop that becomes a way round (issue #22, class 2): as in stop_person_steps_in, something
# comes out of the side opening of the care home's south corridor (x -19.05 .. -17.40 on its
# north wall) about a metre ahead of the robot, but it is a trolley left there: it stays in the
# path for the rest of the walk, and the person keeps pushing toward it. The stop zone stops the
# base for what appeared; once the trolley has proved static, the corridor leads round it to
# the goal. tests/reliability/test_stop_behaviour.cpp checks the stop, the bounded hold and the
# walk round it.
version: 1
name: stop_trolley_left_in_the_way
map: ../aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 0.0}
mode: assisted
route:
  - {x: -12.0, y: -70.2}
goal_tolerance: 0.5
duration: 140
seed: 5
user: {profile: steady, contact: back}
obstacles:
  - {type: moving, radius: 0.3, waypoints: [{x: -18.2, y: -67.6, t: 0}, {x: -18.2, y: -67.6, t: 45.0},
                                            {x: -18.2, y: -70.2, t: 47.0}]}
expect: {success: true, collisions: 0}
