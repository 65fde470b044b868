# A stop with no way round (issue #22, class 2): as in stop_trolley_left_in_the_way, but what
# comes out of the side opening of the care home's south corridor and stays there (a bed, a
# disc of 1.2 m radius) fills the corridor from wall to wall, and the person keeps pushing toward
# it. The robot must stop for it and stay stopped, saying so (way_blocked) for the therapist, and
# touch nothing. tests/reliability/test_stop_behaviour.cpp checks it.
version: 1
name: stop_corridor_blocked
map: ../aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 0.0}
mode: assisted
route:
  - {x: -12.0, y: -70.2}
goal_tolerance: 0.5
duration: 100
seed: 5
user: {profile: steady, contact: back}
obstacles:
  - {type: moving, radius: 1.2, waypoints: [{x: -17.9, y: -66.8, t: 0}, {x: -17.9, y: -66.8, t: 44.0},
                                            {x: -17.9, y: -70.2, t: 47.0}]}
expect: {collisions: 0}
