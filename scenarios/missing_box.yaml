# Unknown terrain (issue 30): flat_10_steps planned with a 2 cm box under the 4th step (left foot)
# that is not there (its error: sinks it flush with the floor). The foot lands 2 cm lower than
# planned: late contact, it goes on down until it finds the floor.
format: wpg-scenario 1
name: missing_box
description: ten steps on flat ground, a planned 2 cm box under the 4th step that is not there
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
  - {side: left,  x: 1.05, y: 0.10,  z: 0.02, duration: 0.8}   # on the box that is not there
  - {side: right, x: 1.35, y: -0.10, duration: 0.8}
  - {side: left,  x: 1.65, y: 0.10,  duration: 0.8}
  - {side: right, x: 1.95, y: -0.10, duration: 0.8}
  - {side: left,  x: 2.25, y: 0.10,  duration: 0.8}
  - {side: right, x: 2.55, y: -0.10, duration: 0.8}
  - {side: left,  x: 2.70, y: 0.10,  duration: 0.8}
terrain:
  - {name: missing, center: [1.05, 0.12, 0.01], size: [0.40, 0.24, 0.02], error: [0, 0, -0.02]}
expect:                         # per mode, derived by tools/study/derive_bounds.py over seeds 1-8
  quintic:
    max_torso_error_deg: 1.5      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 24      # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 45.5 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.326   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.192  # ankle flexion distance to its limits
  cubic:
    max_torso_error_deg: 1.5      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 22.3    # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 46.7 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.323   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.192  # ankle flexion distance to its limits
