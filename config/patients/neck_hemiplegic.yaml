# A patient who cannot push the shoulders smoothly and pushes the neck instead (finding 4).
# Forward from the head pitch, sideways from the hip roll: the head yaw is left out because a
# forward push a few centimetres off the head's middle twists it as a sideways push would.
version: 1
name: neck_hemiplegic
contact: neck
east_west: rotation
inputs:
  head_pitch: 1.0
  hip_roll: 1.0
push_threshold: 3.0
