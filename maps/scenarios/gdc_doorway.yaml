# Through office door d3_502 of UT's GDC 3rd floor (maps/annotations/ut_gdc_3ne_doors.yaml: corners
# (-10.10, -4.10) and (-8.90, -4.10); 0.85 m free at y = -4.10 in the map, x -9.9 .. -9.1) from the
# corridor into the room, straight north on the door's centre line.
version: 1
name: gdc_doorway
map: ../ut_gdc_3ne.yaml
start: {x: -9.5, y: -5.6, yaw: 1.5708}
mode: assisted
route:
  - {x: -9.5, y: -2.9}
goal_tolerance: 0.35
duration: 60
seed: 10
user: {profile: steady, contact: back, speed: 0.25}
expect: {collisions: 0}
