# Follow mode, catching up beside a narrowing (issue 22): in the care home's north corridor
# (x = -4.7) the crutch user sets off with the robot level with them on their left, as after a
# rest it waited out beside them, and walks 4.5 m north past the wall stub at y = -63.3 that
# narrows the corridor's west side to 1.3 m from their line. The robot must regain its place
# ahead on the way there without cutting in beside them: the walk ends in the band.
version: 1
name: follow_care_home_catch_up_at_narrowing
map: ../aaf_care_home.yaml
start: {x: -5.65, y: -66.6, yaw: 1.5708}
mode: follow
route:
  - {x: -4.7, y: -62.3}
duration: 60
seed: 43
user: {profile: crutch, speed: 0.22, start: {x: -4.7, y: -66.8}}
expect: {collisions: 0, success: true}
