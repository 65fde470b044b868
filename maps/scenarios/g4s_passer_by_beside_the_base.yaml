# Inside the stop distance only a motion that leaves (issue #22). From the campaign (g4s_office,
# seed 2, scenario 61): a fatigued walker pushing the neck, two people who step into the way and
# stand a few seconds; 5 cm from one, the blend's rule toward the nearest point let the base slide
# along what it misjudged as that point's plane, into the person. The whole shell's clearance half a second
# ahead must not fall there (motion_guards: leave only).
version: 1
name: g4s_passer_by_beside_the_base
map: ../g4s_office.yaml
start: {x: 12.125, y: 10.525, yaw: 2.4981}
mode: assisted
route:
  - {x: 10.725, y: 11.575}
  - {x: 11.075, y: 12.625}
  - {x: 23.575, y: 26.575}
goal_tolerance: 0.5
duration: 183.2
seed: 848347
user:
  profile: fatigue
  force_scale: 1.512
  speed: 0.225
  contact: neck
obstacles:
  - {type: moving, radius: 0.25, waypoints: [{x: 23.201, y: 26.158, t: 73.94},
      {x: 21.208, y: 23.915, t: 78.35},
      {x: 21.208, y: 23.915, t: 81.42},
      {x: 23.201, y: 26.158, t: 85.82}]}
  - {type: moving, radius: 0.25, waypoints: [{x: 15.586, y: 17.659, t: 24.81},
      {x: 13.566, y: 15.441, t: 29.24},
      {x: 13.566, y: 15.441, t: 34.07},
      {x: 15.586, y: 17.659, t: 38.51}]}
expect: {collisions: 0}
