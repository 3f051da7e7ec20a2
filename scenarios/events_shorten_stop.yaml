# Replanning while walking (issue 14): ten steps of 0.3 m are planned; at 1.5 s the steps from the
# fourth on become 0.2 m long (a shortened step), at 3.2 s the walk stops after the fifth (stop now).
# The planner learns each event at its first trigger after it; both reach a step boundary ahead.
format: wpg-scenario 1
name: events_shorten_stop
description: ten 0.3 m steps planned, shortened to 0.2 m at 1.5 s, stopped after five at 3.2 s
collocation: quintic
step_height: 0.03
final_double_support: 1.0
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
events:
  - name: shorter steps
    t: 1.5
    from_step: 3
    steps:
      - {side: left,  x: 0.95, y: 0.10,  duration: 0.8}
      - {side: right, x: 1.15, y: -0.10, duration: 0.8}
      - {side: left,  x: 1.35, y: 0.10,  duration: 0.8}
      - {side: right, x: 1.55, y: -0.10, duration: 0.8}
      - {side: left,  x: 1.75, y: 0.10,  duration: 0.8}
      - {side: right, x: 1.75, y: -0.10, duration: 0.8}
  - name: stop now
    t: 3.2
    from_step: 5
    steps:
      - {side: left,  x: 1.15, y: 0.10,  duration: 0.8}
expect:                         # per mode, derived by tools/study/derive_bounds.py over seeds 1-8
  quintic:
    max_torso_error_deg: 0.8      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 9.2     # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 29   # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.334   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.255  # ankle flexion distance to its limits
  cubic:
    max_torso_error_deg: 0.8      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 9       # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 29   # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.333   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.255  # ankle flexion distance to its limits
