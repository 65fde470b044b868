version: 1
name: nan_start
map: ../../../../maps/g4s_office.yaml
start: {x: .nan, y: 20.48}
mode: assisted
route: [{x: 13, y: 20}]
