version: 1
name: bad_track
map: ../../../../maps/g4s_office.yaml
start: {x: 12.73, y: 20.48}
mode: follow
user: {profile: crutch, track: {file: ../../../../maps/pedestrians/biwi_hotel.txt, id: 999999}}
