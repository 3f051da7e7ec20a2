# Three stairs up (0.10 m rise, 0.30 m tread), a landing, three stairs down.
format: wpg-scenario 1
name: stairs_up_down
description: three 0.10 m stairs up and three down, one step per tread
step_height: 0.03
final_double_support: 1.0
start:
  left:  {x: 0.0, y: 0.10}
  right: {x: 0.0, y: -0.10}
steps:
  - {side: right, x: 0.30, y: -0.10, z: 0.00, duration: 1.0}
  - {side: left,  x: 0.30, y:  0.10, z: 0.00, duration: 1.0}
  - {side: right, x: 0.60, y: -0.10, z: 0.10, duration: 1.0}
  - {side: left,  x: 0.90, y:  0.10, z: 0.20, duration: 1.0}
  - {side: right, x: 1.20, y: -0.10, z: 0.30, duration: 1.0}
  - {side: left,  x: 1.50, y:  0.10, z: 0.30, duration: 1.0}
  - {side: right, x: 1.50, y: -0.10, z: 0.30, duration: 1.0}
  - {side: left,  x: 1.80, y:  0.10, z: 0.20, duration: 1.0}
  - {side: right, x: 2.10, y: -0.10, z: 0.10, duration: 1.0}
  - {side: left,  x: 2.40, y:  0.10, z: 0.00, duration: 1.0}
  - {side: right, x: 2.40, y: -0.10, z: 0.00, duration: 1.0}
terrain:
  - {name: tread_1, center: [0.60, 0.0, 0.050], size: [0.30, 1.0, 0.10]}
  - {name: tread_2, center: [0.90, 0.0, 0.100], size: [0.30, 1.0, 0.20]}
  - {name: tread_3, center: [1.35, 0.0, 0.150], size: [0.60, 1.0, 0.30]}
  - {name: tread_4, center: [1.80, 0.0, 0.100], size: [0.30, 1.0, 0.20]}
  - {name: tread_5, center: [2.10, 0.0, 0.050], size: [0.30, 1.0, 0.10]}
expect:                         # per mode, derived by tools/study/derive_bounds.py over seeds 1-8
  quintic:
    max_torso_error_deg: 1.3      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 10.1    # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 40.4 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.317   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.024  # ankle flexion distance to its limits
  cubic:
    max_torso_error_deg: 1.3      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 10.1    # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 40.5   # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.314   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.023  # ankle flexion distance to its limits
