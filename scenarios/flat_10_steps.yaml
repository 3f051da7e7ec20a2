# Ten steps of 0.3 m straight ahead on flat ground.
format: wpg-scenario 1
name: flat_10_steps
description: ten steps of 0.3 m on flat ground, 0.8 s each
collocation: quintic
step_height: 0.03          # Delta z_step, m
final_double_support: 1.0  # standing after the last step, s
start:
  left:  {x: 0.0, y: 0.10}
  right: {x: 0.0, y: -0.10}
steps:
  - {side: right, x: 0.15, y: -0.10, duration: 0.8}
  - {side: left,  x: 0.45, y: 0.10,  duration: 0.8}
  - {side: right, x: 0.75, y: -0.10, duration: 0.8}
  - {side: left,  x: 1.05, y: 0.10,  duration: 0.8}
  - {side: right, x: 1.35, y: -0.10, duration: 0.8}
  - {side: left,  x: 1.65, y: 0.10,  duration: 0.8}
  - {side: right, x: 1.95, y: -0.10, duration: 0.8}
  - {side: left,  x: 2.25, y: 0.10,  duration: 0.8}
  - {side: right, x: 2.55, y: -0.10, duration: 0.8}
  - {side: left,  x: 2.70, y: 0.10,  duration: 0.8}
expect:                         # per mode, derived by tools/study/derive_bounds.py over seeds 1-8
  quintic:
    max_torso_error_deg: 0.8      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 10      # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 29.6 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.344   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.261  # ankle flexion distance to its limits
  cubic:
    max_torso_error_deg: 0.8      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 10      # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 29.5 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.343   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.26   # ankle flexion distance to its limits
