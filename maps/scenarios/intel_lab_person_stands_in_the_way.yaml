# The corridor does not turn the base round against the push (issue #22). A person steps into the
# way 4.7 m along the route at t = 10.2 s and stands 3.9 s; the planner's detour round them leads
# back past the base. Following that carrot turned the base round in place; the push then read as
# backward (switched off), so u_h and the corridor's pace were zero and the base stood with status
# ok for the rest of the walk. The corridor now leads only a push it goes along with
# (leads_along, include/walkmate/planning/corridor.hpp): the base waits facing the way and walks
# on once the person has gone. From the chooser campaign (generate on the four chooser maps,
# --seed 11, --mix pushed_clear=2,pushed_obstacles=3,pushed_people=2: intel_lab scenario 5).
version: 1
name: intel_lab_person_stands_in_the_way
map: ../intel_lab.yaml
start: {x: 15.375, y: 3.675, yaw: 0.0354}
mode: assisted
route:
  - {x: 22.425, y: 3.925}
  - {x: 22.975, y: 5.575}
  - {x: 23.275, y: 10.375}
goal_tolerance: 0.5
duration: 109.9
seed: 882976
user:
  profile: fatigue
  force_scale: 0.998
  speed: 0.273
  contact: back
obstacles:
  - {type: moving, radius: 0.25, waypoints: [{x: 20.285, y: 3.224, t: 13.69},
      {x: 20.23, y: 4.773, t: 15.13}]}
  - {type: moving, radius: 0.25, waypoints: [{x: 20.075, y: 4.697, t: 10.2},
      {x: 20.11, y: 3.726, t: 11.35},
      {x: 20.11, y: 3.726, t: 15.22},
      {x: 20.075, y: 4.697, t: 16.37}]}
expect: {success: true, collisions: 0}
