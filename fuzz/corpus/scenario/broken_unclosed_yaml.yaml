version: 1
name: unclosed
map: ../../../../maps/g4s_office.yaml
start: {x: 12.73, y: 20.48
mode: assisted
route: [{x: 13, y: 20}]
