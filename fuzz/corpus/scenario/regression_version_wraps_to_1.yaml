version: 4294967297
name: g4s_minimal
map: ../../../../maps/g4s_office.yaml
start: {x: 12.73, y: 20.48}
mode: non_assisted
route: [{x: 13.5, y: 20.48}]
