version: 1
name: backwards_time
map: ../../../../maps/g4s_office.yaml
start: {x: 12.73, y: 20.48}
mode: assisted
route: [{x: 13, y: 20}]
obstacles: [{type: moving, radius: 0.25, waypoints: [{x: 1, y: 1, t: 5}, {x: 2, y: 2, t: 3}]}]
