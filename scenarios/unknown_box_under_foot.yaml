# Unknown terrain (issue 30): flat_10_steps with a 2 cm box under the 4th step (left foot only) that
# the plan does not know (the planned box is flush with the floor; its error: lifts it). The swing
# foot touches it early, and the stabiliser stops it where it touched.
format: wpg-scenario 1
name: unknown_box_under_foot
description: ten steps on flat ground, a 2 cm box the plan does not know under the 4th step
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
terrain:
  - {name: surprise, center: [1.05, 0.12, -0.01], size: [0.40, 0.24, 0.02], error: [0, 0, 0.02]}
expect:                         # per mode, derived by tools/study/derive_bounds.py over seeds 1-8
  quintic:
    max_torso_error_deg: 1.1      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 13.2    # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 38.8 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.335   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.23   # ankle flexion distance to its limits
  cubic:
    max_torso_error_deg: 1.1      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 13.9    # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 37.9 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.336   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.229  # ankle flexion distance to its limits
