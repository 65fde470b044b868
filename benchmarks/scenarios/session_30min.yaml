# A 30-minute session for the simulation-speed goal (not part of the default suite): a fatigue
# walker along the care home's ground-floor corridor, round the corner and up the 85 m north
# corridor; the run lasts the full 1800 s unless the walk ends first.
version: 1
name: session_30min
map: ../../maps/aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 0.0}
mode: assisted
route:
  - {x: -4.6, y: -70.2}
  - {x: -4.4, y: 15.0}
goal_tolerance: 0.5
duration: 1800
seed: 30
user: {profile: fatigue, contact: back, speed: 0.12}
