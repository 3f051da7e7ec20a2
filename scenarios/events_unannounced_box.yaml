# Replanning while walking (issue 14): the walk is planned to stop in front of a 12.5 cm box the
# planner does not know; at 1.5 s it learns the footholds onto the box, across and down again
# (a new goal, a box that was not announced), from the fifth step on.
format: wpg-scenario 1
name: events_unannounced_box
description: planned to stop before a 12.5 cm box, told at 1.5 s to climb it, cross it and step down
collocation: quintic
step_height: 0.03
final_double_support: 0.65
start:
  left:  {x: 0.0, y: 0.10}
  right: {x: 0.0, y: -0.10}
steps:
  - {side: right, x: 0.30, y: -0.10, duration: 0.8}
  - {side: left,  x: 0.65, y: 0.10,  duration: 0.8}
  - {side: right, x: 1.00, y: -0.10, duration: 0.8}
  - {side: left,  x: 1.00, y: 0.10,  duration: 0.8}              # stop before the box's edge (x = 1.2)
events:
  - name: onto the box
    t: 1.5
    from_step: 4
    steps:
      - {side: right, x: 1.45, y: -0.10, z: 0.125, duration: 1.0}    # step up
      - {side: left,  x: 1.45, y: 0.10,  z: 0.125, duration: 1.0}
      - {side: right, x: 1.85, y: -0.10, z: 0.125, duration: 0.85}
      - {side: left,  x: 2.15, y: 0.10,  z: 0.125, duration: 0.85}
      - {side: right, x: 2.15, y: -0.10, z: 0.125, duration: 0.85}   # at the far edge (x = 2.4)
      - {side: left,  x: 2.65, y: 0.10,  duration: 1.0}              # step down
      - {side: right, x: 2.65, y: -0.10, duration: 1.0}
      - {side: left,  x: 3.00, y: 0.10,  duration: 0.8}
      - {side: right, x: 3.00, y: -0.10, duration: 0.8}
terrain:
  - {name: box, center: [1.8, 0.0, 0.0625], size: [1.2, 1.2, 0.125]}
expect:                         # per mode, derived by tools/study/derive_bounds.py over seeds 1-8
  quintic:
    max_torso_error_deg: 1.5      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 14.2    # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 39.9 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.288   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.008  # ankle flexion distance to its limits
  cubic:
    max_torso_error_deg: 1.6      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 15.1    # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 39.9 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.29    # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.008  # ankle flexion distance to its limits
