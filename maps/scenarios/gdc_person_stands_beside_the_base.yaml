# A way round must not start inside the stop distance (issue #22, class 2). From a generated
# campaign (ut_gdc_3ne, seed 13, scenario 10): a tremor walker, a passer-by steps into the way
# and walks back to stand where the route passes, and the base ends up squeezed 2 cm from them.
# Once they proved static the corridor's way round led the base along them into a touch; from
# inside the stop distance only the blend's rules for leaving may move it.
version: 1
name: gdc_person_stands_beside_the_base
map: ../ut_gdc_3ne.yaml
start: {x: -42.425, y: -3.125, yaw: -2.2455}
mode: assisted
route:
  - {x: -43.225, y: -4.125}
  - {x: -51.775, y: -4.275}
  - {x: -54.575, y: -7.575}
  - {x: -54.575, y: -11.275}
goal_tolerance: 0.5
duration: 147.1
seed: 890730
user:
  profile: tremor
  force_scale: 0.766
  speed: 0.244
  contact: back
obstacles:
  - {type: moving, radius: 0.25, waypoints: [{x: -48.085, y: -4.21, t: 8.53},
      {x: -45.085, y: -4.171, t: 12.74},
      {x: -45.085, y: -4.171, t: 16.61},
      {x: -48.085, y: -4.21, t: 20.82}]}
  - {type: moving, radius: 0.25, waypoints: [{x: -53.675, y: -11.275, t: 7.21},
      {x: -53.675, y: -7.775, t: 11.48},
      {x: -53.695, y: -7.929, t: 11.67},
      {x: -51.754, y: -5.641, t: 15.33}]}
expect: {collisions: 0}
