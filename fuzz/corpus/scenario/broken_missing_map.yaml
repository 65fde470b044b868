version: 1
name: missing_map
map: ../../../../maps/no_such_building.yaml
start: {x: 1, y: 2}
mode: assisted
route: [{x: 13, y: 20}]
