version: 1
name: no_route
map: ../../../../maps/g4s_office.yaml
start: {x: 12.73, y: 20.48}
mode: assisted
