# walkmate planner configuration: every key is optional; the values below are the defaults.
# Units SI (m, s, rad); frames REP-103. Loaded and validated at start-up
# (walkmate::load_planner_config): unknown keys and out-of-range values are errors.

# Compliance law (docs/method.md eq. 4): f(d) = A + (K - A) / (C + e^(-B (d - M)))^(1/v).
# With lower=0, upper=1, c=1, v=1, midpoint_m=1 it is the study's R_c(d) = 1/(1+e^(-B(d-1))).
compliance:
  lower: 0.0        # A
  upper: 1.0        # K
  c: 1.0            # C, > 0
  v: 1.0            # v, > 0
  midpoint_m: 1.0   # M: half compliance 1 m from the nearest obstacle
  growth: 6.0       # B (1/m): R_c = 0.95 at 1.5 m, 0.05 at 0.5 m

# Base motion limits: the clinical trial's (0.35 m/s, 0.3 m/s^2) and ALMotion's angular defaults.
limits:
  max_speed: 0.35   # m/s, at most 0.55 (ALMotion's cap)
  max_accel: 0.3    # m/s^2
  max_omega: 1.0    # rad/s
  max_alpha: 0.75   # rad/s^2

control:
  rate_hz: 50.0          # Pepper's motion cycle
  stop_distance_m: 0.10  # ALMotion's tangential security distance
  horizon_s: 0.6         # clearance prediction horizon of the blend

sensor_layout: pepper_sensors.yaml        # relative to this file; empty = built-in Pepper layout
# Per-patient options (input joints and gains, reversed orientation for front-shoulder pushing,
# backward motion (off by default), rotation or lateral for east/west) live in the patient's
# profile; empty = the default profile.
patient_profile: patients/example.yaml
