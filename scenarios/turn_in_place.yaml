# Turning in place by 90 degrees to the left, 15 degrees per step, the soles on a circle of 0.11 m
# about the turn's centre: at 0.10 the turning heel passed 3.6 mm from the other sole and touched it.
format: wpg-scenario 1
name: turn_in_place
description: a 90 degree turn on the spot in steps of 15 degrees
step_height: 0.03
final_double_support: 1.0
start:
  left:  {x: 0.0, y: 0.11}
  right: {x: 0.0, y: -0.11}
steps:
  - {side: left,  x: -0.0285, y: 0.1063, yaw: 0.2618, duration: 0.9}
  - {side: right, x: 0.0285, y: -0.1063, yaw: 0.2618, duration: 0.9}
  - {side: left,  x: -0.0550, y: 0.0953, yaw: 0.5236, duration: 0.9}
  - {side: right, x: 0.0550, y: -0.0953, yaw: 0.5236, duration: 0.9}
  - {side: left,  x: -0.0778, y: 0.0778, yaw: 0.7854, duration: 0.9}
  - {side: right, x: 0.0778, y: -0.0778, yaw: 0.7854, duration: 0.9}
  - {side: left,  x: -0.0953, y: 0.0550, yaw: 1.0472, duration: 0.9}
  - {side: right, x: 0.0953, y: -0.0550, yaw: 1.0472, duration: 0.9}
  - {side: left,  x: -0.1063, y: 0.0285, yaw: 1.3090, duration: 0.9}
  - {side: right, x: 0.1063, y: -0.0285, yaw: 1.3090, duration: 0.9}
  - {side: left,  x: -0.1100, y: 0.0000, yaw: 1.5708, duration: 0.9}
  - {side: right, x: 0.1100, y: -0.0000, yaw: 1.5708, duration: 0.9}
expect:                         # per mode, derived by tools/study/derive_bounds.py over seeds 1-8
  quintic:
    max_torso_error_deg: 0.9        # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 9.8     # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 23.5 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.445   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.373  # ankle flexion distance to its limits
  cubic:
    max_torso_error_deg: 0.9        # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 9.6     # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 23   # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.446   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.373  # ankle flexion distance to its limits
