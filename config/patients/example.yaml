# Patient profile for the intent estimator (include/walkmate/intent/patient_profile.hpp).
# Every key but `version` is optional; the values below are the defaults unless noted.
version: 1
name: example
contact: back            # back | front_shoulders | neck: where the person's hands are
orientation: normal      # normal | reversed: reversed for front-shoulder pushing (the person
                         # stands in front and the base drives backwards, away from them)
backward: false          # backward motion (a pull); off on the medical team's advice
east_west: rotation      # rotation | lateral: what a sideways push asks for (patients
                         # preferred rotation)
inputs:                  # joints read, each with a gain in (0, 10]; absent joints are ignored.
  knee_pitch: 1.0        # forward/backward
  hip_pitch: 1.0         # forward/backward
  hip_roll: 1.0          # east/west
  # head_pitch: 1.0      # neck contact only: forward/backward (e.g. a hemiplegic patient)
  # head_yaw: 1.0        # neck contact only: east/west, but an off-centre forward push
                         # twists it too (neck_hemiplegic.yaml reads hip_roll instead)
speed_gain: 0.0175       # m/s per N of forward push above the deadband
turn_gain: 0.06          # rad/s per N of sideways push above the deadband
push_threshold: 4.0      # N, the initial push threshold K
adapt: true              # learn this person's noise floor, threshold and gain online
