version: 1
name: outside
map: ../../../../maps/g4s_office.yaml
start: {x: 500, y: 20.48}
mode: assisted
route: [{x: 13, y: 20}]
