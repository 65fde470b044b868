# Follow mode, a walk that turns back toward the robot (issue 22, class 4): in the care home's
# hall (x -15.6 .. -3, y 12.7 .. 16.2) the crutch user walks 6 m east along y = 13.6, turns
# round and walks 5 m back west, into the space the robot held ahead of them. The robot must get
# out of their way and keep the proxemic minimum (0.5 m, footprint to the person's centre)
# while it takes its place on their other side. The person starts 1 m behind the robot.
version: 1
name: follow_care_home_turn_back
map: ../aaf_care_home.yaml
start: {x: -13.0, y: 13.6, yaw: 0.0}
mode: follow
route:
  - {x: -8.0, y: 13.6}
  - {x: -8.6, y: 13.7}
  - {x: -13.0, y: 13.7}
duration: 120
seed: 31
user: {profile: crutch, speed: 0.22}
expect: {collisions: 0, success: true}
