# Side steps to the left, 0.15 m each, then back.
format: wpg-scenario 1
name: lateral_steps
description: four side steps of 0.15 m to the left and four back
step_height: 0.03
final_double_support: 1.0
start:
  left:  {x: 0.0, y: 0.10}
  right: {x: 0.0, y: -0.10}
steps:
  - {side: left,  x: 0.0, y: 0.25,  duration: 0.9}
  - {side: right, x: 0.0, y: 0.05,  duration: 0.9}
  - {side: left,  x: 0.0, y: 0.40,  duration: 0.9}
  - {side: right, x: 0.0, y: 0.20,  duration: 0.9}
  - {side: right, x: 0.0, y: 0.05,  duration: 0.9}
  - {side: left,  x: 0.0, y: 0.25,  duration: 0.9}
  - {side: right, x: 0.0, y: -0.10, duration: 0.9}
  - {side: left,  x: 0.0, y: 0.10,  duration: 0.9}
expect:                         # per mode, derived by tools/study/derive_bounds.py over seeds 1-8
  quintic:
    max_torso_error_deg: 0.8      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 8.9     # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 24.8 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.372   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.329  # ankle flexion distance to its limits
  cubic:
    max_torso_error_deg: 0.8      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 8.8       # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 24.8 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.372   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.329  # ankle flexion distance to its limits
