# Unknown terrain (issue 30): flat_10_steps on a 2 cm floor that drops to the floor's 0 from
# x = 1.2 m, a step down the plan does not know (the planned floor goes on at 2 cm; its error sinks
# it). Every foot from the 5th step on lands 2 cm lower than planned: late contact.
format: wpg-scenario 1
name: unknown_step_down
description: ten steps, a 2 cm step down from x = 1.2 m that the plan does not know
collocation: quintic
step_height: 0.03          # Delta z_step, m
final_double_support: 1.0  # standing after the last step, s
start:
  left:  {x: 0.0, y: 0.10, z: 0.02}
  right: {x: 0.0, y: -0.10, z: 0.02}
steps:
  - {side: right, x: 0.15, y: -0.10, z: 0.02, duration: 0.8}
  - {side: left,  x: 0.45, y: 0.10,  z: 0.02, duration: 0.8}
  - {side: right, x: 0.75, y: -0.10, z: 0.02, duration: 0.8}
  - {side: left,  x: 1.05, y: 0.10,  z: 0.02, duration: 0.8}
  - {side: right, x: 1.35, y: -0.10, z: 0.02, duration: 0.8}
  - {side: left,  x: 1.65, y: 0.10,  z: 0.02, duration: 0.8}
  - {side: right, x: 1.95, y: -0.10, z: 0.02, duration: 0.8}
  - {side: left,  x: 2.25, y: 0.10,  z: 0.02, duration: 0.8}
  - {side: right, x: 2.55, y: -0.10, z: 0.02, duration: 0.8}
  - {side: left,  x: 2.70, y: 0.10,  z: 0.02, duration: 0.8}
terrain:
  - {name: upper, center: [0.5, 0.0, 0.01], size: [1.4, 2.0, 0.02]}
  - {name: lower, center: [2.1, 0.0, 0.01], size: [1.8, 2.0, 0.02], error: [0, 0, -0.02]}
expect:                         # per mode, derived by tools/study/derive_bounds.py over seeds 1-8
  quintic:
    max_torso_error_deg: 1.5      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 17.5    # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 42.9 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.332   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.234  # ankle flexion distance to its limits
  cubic:
    max_torso_error_deg: 1.5      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 16.8    # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 42   # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.33    # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.234  # ankle flexion distance to its limits
