# The corridor leads through a gap whose nearest points lie ahead (issue #22). An unmapped box
# (0.68 x 0.43 m) stands on the route with a wall beside it; the corridor passes between them.
# At the gap's mouth the nearest point lies ahead of the base (d 0.45-0.65 m, R_c 0.03-0.07), so
# every forward motion points partly at it, and the study's rule, toward the obstacle at most
# R_c times the push, held the corridor's lead too: the base stood at the mouth with status ok
# while the person pushed, and the walk ran out of time. The corridor's share of that motion is
# now kept when the footprint's lane along the corridor's lead is clear for its stopping zone
# (controller/corridor_lane.hpp); the person's share is still reduced by R_c. From the chooser
# campaign (generate on the four chooser maps, --seed 11, --mix pushed_clear=2,
# pushed_obstacles=3,pushed_people=2: willow_garage scenario 6).
version: 1
name: willow_box_and_wall_gap
map: ../willow_garage.yaml
start: {x: 29.35, y: 8.85, yaw: 0.8409}
mode: assisted
route:
  - {x: 32.75, y: 12.65}
  - {x: 33.85, y: 15.65}
  - {x: 34.85, y: 17.25}
  - {x: 34.85, y: 18.95}
goal_tolerance: 0.5
duration: 96
seed: 514811
user:
  profile: tremor
  force_scale: 0.926
  speed: 0.288
  contact: back
obstacles:
  - {type: box, x: 32.355, y: 14.344, yaw: 0.4179, size_x: 0.586, size_y: 0.439}
  - {type: box, x: 31.098, y: 10.769, yaw: -0.0002, size_x: 0.675, size_y: 0.428}
expect: {success: true, collisions: 0}
