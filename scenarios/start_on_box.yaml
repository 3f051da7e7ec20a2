# Starting on a box: both feet stand on a 12.5 cm box, the robot takes two steps on it and steps
# down to the floor at its edge (x = 0.5), then walks on. The robot is placed on the box.
format: wpg-scenario 1
name: start_on_box
description: starts on a 12.5 cm box and steps down to the floor
collocation: quintic
step_height: 0.03           # Delta z_step, m
final_double_support: 0.65  # s
start:
  left:  {x: 0.0, y: 0.10, z: 0.125}
  right: {x: 0.0, y: -0.10, z: 0.125}
steps:
  - {side: right, x: 0.30, y: -0.10, z: 0.125, duration: 0.85}
  - {side: left,  x: 0.30, y: 0.10,  z: 0.125, duration: 0.85}   # at the edge (x = 0.5)
  - {side: right, x: 0.75, y: -0.10, duration: 1.0}              # step down
  - {side: left,  x: 0.75, y: 0.10,  duration: 1.0}
  - {side: right, x: 1.10, y: -0.10, duration: 0.8}
  - {side: left,  x: 1.45, y: 0.10,  duration: 0.8}
  - {side: right, x: 1.45, y: -0.10, duration: 0.8}
terrain:
  - {name: box, center: [0.0, 0.0, 0.0625], size: [1.0, 1.2, 0.125]}
expect:                         # per mode, derived by tools/study/derive_bounds.py over seeds 1-8
  quintic:
    max_torso_error_deg: 1        # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 9.8     # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 34   # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.326   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.012  # ankle flexion distance to its limits
  cubic:
    max_torso_error_deg: 1        # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 9.6     # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 33.3 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.324   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.012  # ankle flexion distance to its limits
