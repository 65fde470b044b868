# A problem of form (expect.success) and three in the map it names: the start and both route
# points lie outside aaf_care_home's grid. Validate lists all four.
version: 1
name: form_and_map_problems
map: ../../../../maps/aaf_care_home.yaml
start: {x: 5000.0, y: -70.2, yaw: 0.0}
mode: assisted
route:
  - {x: -16.0, y: 9000.0}
  - {x: -9000.0, y: -70.2}
expect: {success: maybe}
