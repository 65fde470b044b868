# A patient who cannot push the shoulders smoothly and pushes the neck instead (finding 4).
# The push at the neck reaches the legs through the torso: forward from the knee and hip pitch
# (their difference, so that a lean on the head is not read as a pull), sideways from the hip
# roll. The head joints are left out: the head pitch's lever is a few centimetres, so a lean
# outweighs the push there, and a forward push off the head's middle twists the head yaw as a
# sideways push would.
version: 1
name: neck_hemiplegic
contact: neck
east_west: rotation
inputs:
  knee_pitch: 1.0
  hip_pitch: 1.0
  hip_roll: 1.0
push_threshold: 3.0
