# A patient who cannot push the shoulders smoothly and pushes the neck instead (finding 4).
version: 1
name: neck_hemiplegic
contact: neck
east_west: rotation
inputs:
  head_pitch: 1.0
  head_yaw: 1.0
push_threshold: 3.0
