# Long steps: the swing foot travels 0.6 to 0.7 m per step on flat ground (toe-off grows with it).
format: wpg-scenario 1
name: long_steps
description: swing-foot travel of 0.6 to 0.7 m per step on flat ground
step_height: 0.03
final_double_support: 1.0
start:
  left:  {x: 0.0, y: 0.10}
  right: {x: 0.0, y: -0.10}
steps:                     # travel of the swing foot per step (L_step) in the comments
  - {side: right, x: 0.25, y: -0.10, duration: 0.9}   # 0.25
  - {side: left,  x: 0.60, y: 0.10,  duration: 0.9}   # 0.60
  - {side: right, x: 0.85, y: -0.10, duration: 0.9}   # 0.60
  - {side: left,  x: 1.25, y: 0.10,  duration: 1.0}   # 0.65
  - {side: right, x: 1.55, y: -0.10, duration: 1.0}   # 0.70
  - {side: left,  x: 1.90, y: 0.10,  duration: 1.0}   # 0.65
  - {side: right, x: 2.25, y: -0.10, duration: 1.0}   # 0.70
  - {side: left,  x: 2.60, y: 0.10,  duration: 1.0}   # 0.70
  - {side: right, x: 2.85, y: -0.10, duration: 0.9}   # 0.60
  - {side: left,  x: 2.85, y: 0.10,  duration: 0.9}   # 0.25
expect:                         # per mode, derived by tools/study/derive_bounds.py over seeds 1-8
  quintic:
    max_torso_error_deg: 0.9      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 10      # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 30.2 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.31    # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.245  # ankle flexion distance to its limits
  cubic:
    max_torso_error_deg: 0.9      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 9.6     # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 29.8 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.308   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.245  # ankle flexion distance to its limits
