# The paper's evaluation (Sec. V, Fig. 9): up and down a 12.5 cm platform, 20 steps, 17.6 s,
# step lengths 0 to 0.7 m, step durations 0.8 to 1 s.
format: wpg-scenario 1
name: platform_12_5cm
description: up and down a 12.5 cm platform, 20 steps, 17.6 s (the paper's evaluation)
collocation: quintic
step_height: 0.03           # Delta z_step, m (paper)
final_double_support: 0.65  # s; 16.95 s of steps + 0.65 s = 17.6 s
start:
  left:  {x: 0.0, y: 0.10}
  right: {x: 0.0, y: -0.10}
steps:
  - {side: right, x: 0.30, y: -0.10, duration: 0.8}
  - {side: left,  x: 0.65, y: 0.10,  duration: 0.8}
  - {side: right, x: 1.00, y: -0.10, duration: 0.8}
  - {side: left,  x: 1.00, y: 0.10,  duration: 0.8}              # stop before the platform edge (x = 1.2)
  - {side: right, x: 1.45, y: -0.10, z: 0.125, duration: 1.0}    # step up
  - {side: left,  x: 1.45, y: 0.10,  z: 0.125, duration: 1.0}
  - {side: right, x: 1.85, y: -0.10, z: 0.125, duration: 0.85}
  - {side: left,  x: 2.15, y: 0.10,  z: 0.125, duration: 0.85}
  - {side: right, x: 2.15, y: -0.10, z: 0.125, duration: 0.85}   # at the far edge (x = 2.4)
  - {side: left,  x: 2.65, y: 0.10,  duration: 1.0}              # step down
  - {side: right, x: 2.65, y: -0.10, duration: 1.0}
  - {side: left,  x: 3.00, y: 0.10,  duration: 0.8}
  - {side: right, x: 3.35, y: -0.10, duration: 0.8}
  - {side: left,  x: 3.70, y: 0.10,  duration: 0.8}
  - {side: right, x: 4.05, y: -0.10, duration: 0.8}
  - {side: left,  x: 4.40, y: 0.10,  duration: 0.8}
  - {side: right, x: 4.75, y: -0.10, duration: 0.8}
  - {side: left,  x: 5.10, y: 0.10,  duration: 0.8}
  - {side: right, x: 5.45, y: -0.10, duration: 0.8}
  - {side: left,  x: 5.45, y: 0.10,  duration: 0.8}
terrain:
  - {name: platform, center: [1.8, 0.0, 0.0625], size: [1.2, 1.2, 0.125], error: [0, 0, 0]}  # error: the terrain-error axis of sweeps/paper_terrain_error.yaml
expect:                         # per mode, derived by tools/study/derive_bounds.py over seeds 1-8
  quintic:
    max_torso_error_deg: 1.3      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 10.6    # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 36.3 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.27    # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.008  # ankle flexion distance to its limits
  cubic:
    max_torso_error_deg: 1.3      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 9.7     # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 35.9 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.269   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.01   # ankle flexion distance to its limits
