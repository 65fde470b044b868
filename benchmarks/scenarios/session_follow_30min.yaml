# A 30-minute follow session for the simulation-speed goal (not part of the default suite): a
# crutch user walks the laps of session_loop_30min.yaml (the care home's ground-floor loop) and
# the robot follows beside them; the run lasts the full 1800 s unless the walk ends first.
version: 1
name: session_follow_30min
map: ../../maps/aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 0.0}
mode: follow
route:
  # lap 1
  - {x: -4.6, y: -70.2}
  - {x: -4.6, y: -64.3}
  - {x: -34.0, y: -64.3}
  - {x: -34.0, y: -70.2}
  # lap 2
  - {x: -4.6, y: -70.2}
  - {x: -4.6, y: -64.3}
  - {x: -34.0, y: -64.3}
  - {x: -34.0, y: -70.2}
  # lap 3
  - {x: -4.6, y: -70.2}
  - {x: -4.6, y: -64.3}
  - {x: -34.0, y: -64.3}
  - {x: -34.0, y: -70.2}
  # lap 4
  - {x: -4.6, y: -70.2}
  - {x: -4.6, y: -64.3}
  - {x: -34.0, y: -64.3}
  - {x: -34.0, y: -70.2}
  # lap 5
  - {x: -4.6, y: -70.2}
  - {x: -4.6, y: -64.3}
  - {x: -34.0, y: -64.3}
  - {x: -34.0, y: -70.2}
  # lap 6
  - {x: -4.6, y: -70.2}
  - {x: -4.6, y: -64.3}
  - {x: -34.0, y: -64.3}
  - {x: -34.0, y: -70.2}
  # lap 7
  - {x: -4.6, y: -70.2}
  - {x: -4.6, y: -64.3}
  - {x: -34.0, y: -64.3}
  - {x: -34.0, y: -70.2}
  # lap 8
  - {x: -4.6, y: -70.2}
  - {x: -4.6, y: -64.3}
  - {x: -34.0, y: -64.3}
  - {x: -34.0, y: -70.2}
  # lap 9
  - {x: -4.6, y: -70.2}
  - {x: -4.6, y: -64.3}
  - {x: -34.0, y: -64.3}
  - {x: -34.0, y: -70.2}
  # lap 10
  - {x: -4.6, y: -70.2}
  - {x: -4.6, y: -64.3}
  - {x: -34.0, y: -64.3}
  - {x: -34.0, y: -70.2}
  # the way out: the goal is a point the laps never pass, so the run lasts the full duration
  - {x: -34.0, y: -50.0}
goal_tolerance: 0.5
duration: 1800
seed: 31
user: {profile: crutch, speed: 0.22}
