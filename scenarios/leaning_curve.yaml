# The curve of curve_r1_2 (radius 1.2 m, 96 degrees) with the torso leaning 0.1 rad forward and
# 0.05 rad to the right: the lean is reached over the first double support and held while the
# torso turns with the feet, so the rotational terms of eq. (4) enter Stage 4.
format: wpg-scenario 1
name: leaning_curve
description: the 1.2 m curve with the torso leaning 0.1 rad forward and 0.05 rad to the right
step_height: 0.03
torso: {pitch: 0.1, roll: 0.05}  # rad: forward, to the right (about the torso x axis)
final_double_support: 1.0
start:
  left:  {x: 0.0, y: 0.10}
  right: {x: 0.0, y: -0.10}
steps:
  - {side: right, x: 0.1809, y: -0.0873, yaw: 0.13963, duration: 0.8}
  - {side: left,  x: 0.3032, y: 0.1426, yaw: 0.27925, duration: 0.8}
  - {side: right, x: 0.5288, y: 0.0124, yaw: 0.41888, duration: 0.8}
  - {side: left,  x: 0.5829, y: 0.2671, yaw: 0.55851, duration: 0.8}
  - {side: right, x: 0.8356, y: 0.2041, yaw: 0.69813, duration: 0.8}
  - {side: left,  x: 0.8175, y: 0.4640, yaw: 0.83776, duration: 0.8}
  - {side: right, x: 1.0777, y: 0.4730, yaw: 0.97738, duration: 0.8}
  - {side: left,  x: 0.9887, y: 0.7178, yaw: 1.11701, duration: 0.8}
  - {side: right, x: 1.2364, y: 0.7983, yaw: 1.25664, duration: 0.8}
  - {side: left,  x: 1.0833, y: 1.0090, yaw: 1.39626, duration: 0.8}
  - {side: right, x: 1.2992, y: 1.1546, yaw: 1.53589, duration: 0.8}
  - {side: left,  x: 1.0940, y: 1.3150, yaw: 1.67552, duration: 0.8}
  - {side: right, x: 1.2929, y: 1.3359, yaw: 1.67552, duration: 0.8}
expect:                         # per mode, derived by tools/study/derive_bounds.py over seeds 1-8
  quintic:
    max_torso_error_deg: 1        # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 10      # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 26.3 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.388   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.311   # ankle flexion distance to its limits
  cubic:
    max_torso_error_deg: 1        # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 9.6      # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 25.9 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.388   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.311   # ankle flexion distance to its limits
