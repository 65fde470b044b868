# Pepper's base sensors for walkmate (read by walkmate::load_sensor_layout()).
# Must stay equal to walkmate::pepper_sensor_layout() (tests/perception checks this).
# Frames: poses are base_T_sensor in base_footprint (on the floor under the knee axis, REP-103:
# x forward, y left, yaw counter-clockwise); heights above the floor; metres, radians, Hz.
# Sources: docs/pepper-platform.md (sections cited per entry).

# The height band that matters for the base: floor to just above the shell (0.385 m, section 1.2).
band: {min_z: 0.0, max_z: 0.4}

# Horizontal "surrounding" lasers D/E/F (section 3): URDF projected frames (3.2), emitters
# 0.334 - 0.300 = 0.034 m above the floor (3.1), 15 segments each over a 60 deg HFOV (3.3).
# Range 0.1-3.0 m is the drivers' clamp (UNCONFIRMED officially, 3.3); 6.66 Hz per laser (3.1).
# fov 1.0471975511965976 = 60 deg; side yaw 1.75728 = +-100.7 deg. noise_std is our assumption.
lasers:
  - name: laser_front
    pose: {x: 0.0562, y: 0.0, yaw: 0.0}
    height: 0.034
    beam_count: 15
    fov: 1.0471975511965976
    range_min: 0.1
    range_max: 3.0
    rate_hz: 6.66
    noise_std: 0.02
  - name: laser_left
    pose: {x: -0.018, y: 0.0899, yaw: 1.75728}
    height: 0.034
    beam_count: 15
    fov: 1.0471975511965976
    range_min: 0.1
    range_max: 3.0
    rate_hz: 6.66
    noise_std: 0.02
  - name: laser_right
    pose: {x: -0.018, y: -0.0899, yaw: -1.75728}
    height: 0.034
    beam_count: 15
    fov: 1.0471975511965976
    range_min: 0.1
    range_max: 3.0
    rate_hz: 6.66
    noise_std: 0.02

# Sonars (section 4.1): front (0.0699, 0) 0.232 m high, back (-0.0718, 0) 0.281 m high facing
# back (yaw pi = 3.141592653589793); 60 deg cone; operational range 0.15-2.5 m [doc]. Refresh
# rate UNCONFIRMED: 10 Hz, as naoqi_driver polls. noise_std 0.03 = the 0.03 m resolution [doc].
sonars:
  - name: sonar_front
    pose: {x: 0.0699, y: 0.0, yaw: 0.0}
    height: 0.232
    cone: 1.0471975511965976
    range_min: 0.15
    range_max: 2.5
    rate_hz: 10.0
    noise_std: 0.03
  - name: sonar_back
    pose: {x: -0.0718, y: 0.0, yaw: 3.141592653589793}
    height: 0.281
    cone: 1.0471975511965976
    range_min: 0.15
    range_max: 2.5
    rate_hz: 10.0
    noise_std: 0.03

# Infrared spots (section 4.2): binary; placement and range UNCONFIRMED. Assumed at the front
# corners of the shell looking forward-outward (+-0.35 rad), 0.10 m high, 0.5 m range.
infrared:
  - name: infrared_left
    pose: {x: 0.12, y: 0.10, yaw: 0.35}
    height: 0.10
    range: 0.5
  - name: infrared_right
    pose: {x: 0.12, y: -0.10, yaw: -0.35}
    height: 0.10
    range: 0.5

# Bumpers (section 4.3): URDF frames at the base corners, 0.07 m above the floor, facing
# +-0.48886 rad (28 deg) and pi.
bumpers:
  - name: bumper_front_left
    pose: {x: 0.129, y: 0.227, yaw: 0.48886}
    height: 0.07
  - name: bumper_front_right
    pose: {x: 0.129, y: -0.227, yaw: -0.48886}
    height: 0.07
  - name: bumper_back
    pose: {x: -0.251, y: 0.0, yaw: 3.141592653589793}
    height: 0.07
