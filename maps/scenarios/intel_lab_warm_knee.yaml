# A heavy leaner at force scale 1.4 on a 22 m walk (issue 22, class 3; from the generated campaign,
# seed 11, scenario 36): the knee warms past the estimator's warning. The walk goes on with the
# request to lean less and a gain that takes a lighter push, and stops only at Pepper's status 2;
# the knee stays below it here and the goal is reached.
version: 1
name: intel_lab_warm_knee
map: ../intel_lab.yaml
start: {x: 17.475, y: 3.775, yaw: -3.1113}
mode: assisted
route:
  - {x: 22.425, y: 3.925}
  - {x: 23.275, y: 9.925}
  - {x: 22.925, y: 15.675}
  - {x: 21.275, y: 20.275}
goal_tolerance: 0.5
duration: 161.3
seed: 732737
user:
  profile: heavy_leaner
  force_scale: 1.399
  speed: 0.264
  contact: front_shoulders
expect: {collisions: 0, success: true}
