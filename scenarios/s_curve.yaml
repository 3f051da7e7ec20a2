# Walking forward while turning: an S of two arcs of radius 2 m, 48 degrees to the left, then 48
# degrees back to the right, 6 degrees of heading per step; the torso turns with the feet.
format: wpg-scenario 1
name: s_curve
description: walking forward while turning, 48 degrees left then 48 degrees right, radius 2 m
step_height: 0.03
final_double_support: 1.0
start:
  left:  {x: 0.0, y: 0.10}
  right: {x: 0.0, y: -0.10}
steps:
  - {side: right, x: 0.2195, y: -0.0885, yaw: 0.10472, duration: 0.8}
  - {side: left,  x: 0.3950, y: 0.1415, yaw: 0.20944, duration: 0.8}
  - {side: right, x: 0.6489, y: 0.0028, yaw: 0.31416, duration: 0.8}
  - {side: left,  x: 0.7728, y: 0.2643, yaw: 0.41888, duration: 0.8}
  - {side: right, x: 1.0500, y: 0.1813, yaw: 0.52360, duration: 0.8}
  - {side: left,  x: 1.1168, y: 0.4629, yaw: 0.62832, duration: 0.8}
  - {side: right, x: 1.4052, y: 0.4394, yaw: 0.73304, duration: 0.8}
  - {side: left,  x: 1.4120, y: 0.7287, yaw: 0.83776, duration: 0.8}
  - {side: right, x: 1.7012, y: 0.7355, yaw: 0.73304, duration: 0.8}
  - {side: left,  x: 1.7382, y: 1.0224, yaw: 0.62832, duration: 0.8}
  - {side: right, x: 2.0226, y: 0.9689, yaw: 0.52360, duration: 0.8}
  - {side: left,  x: 2.1184, y: 1.2419, yaw: 0.41888, duration: 0.8}
  - {side: right, x: 2.3854, y: 1.1305, yaw: 0.31416, duration: 0.8}
  - {side: left,  x: 2.5360, y: 1.3776, yaw: 0.20944, duration: 0.8}
  - {side: right, x: 2.7740, y: 1.2131, yaw: 0.10472, duration: 0.8}
  - {side: left,  x: 2.9726, y: 1.4235, yaw: 0.00000, duration: 0.8}
  - {side: right, x: 2.9726, y: 1.2235, yaw: 0.00000, duration: 0.8}
expect:                         # per mode, derived by tools/study/derive_bounds.py over seeds 1-8
  quintic:
    max_torso_error_deg: 0.9      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 9.9      # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 27   # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.349   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.278  # ankle flexion distance to its limits
  cubic:
    max_torso_error_deg: 0.9      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 9.8      # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 26.6 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.35    # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.278  # ankle flexion distance to its limits
