# A 30-minute session for the long-session reliability tests (tests/reliability): ten laps of
# the care home's ground-floor loop, counter-clockwise with left turns only: east along the
# south corridor (y = -70.2), north up the east link (x = -4.6), west along the north corridor
# (y = -64.3), south down the west link (x = -34.0). The centre line keeps at least 0.70 m from
# every occupied cell of the map (one lap is 70.6 m). Ten laps (706 m) are more than a walker at
# the 0.35 m/s limit covers in 1800 s; the last point, up the west corridor, is never passed on a
# lap, so the run lasts the full duration. The tests run it once per profile (user.profile and,
# for the crutch user, mode follow are set there).
version: 1
name: session_loop_30min
map: ../../maps/aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 0.0}
mode: assisted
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
user: {profile: steady, contact: back}
expect: {collisions: 0}
