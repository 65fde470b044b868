version: 1
name: g4s_follow_recorded_walk
map: ../../../../maps/g4s_office.yaml
start: {x: 12.73, y: 20.48, yaw: 0.0}
mode: follow
user:
  profile: crutch
  track:
    file: ../../../../maps/pedestrians/biwi_hotel.txt
    id: 12
    frame_dt: 0.04
    time_scale: 2.0
    transform: {x: 3.0, y: 1.0, yaw: 0.0}
