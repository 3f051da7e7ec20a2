# The velocity-command mode (issue 14): no footholds are given; the online planner generates them
# from the command in force at each trigger (4 steps ahead, within the reach of robot.yaml) and the
# robot follows: straight on, then a left curve, sideways, and a stop.
format: wpg-scenario 1
name: command_walk
description: velocity commands (straight, curve, sideways, stop), footsteps generated online
step_height: 0.03
final_double_support: 1.0
horizon: 4                   # steps generated ahead at each replan
start:
  left:  {x: 0.0, y: 0.10}
  right: {x: 0.0, y: -0.10}
command:
  step_duration: 0.8         # T_step of the generated steps, s
  width: 0.2                 # lateral foot distance walking straight, m
  max_turn: 0.2              # largest yaw of a swing foot from the stance foot, rad
  max_acceleration: 0.1      # the walking velocity follows a command at most this fast, m/s^2
  max_angular_acceleration: 0.1  # and the yaw rate, rad/s^2
  velocities:                # from t on: vx, vy [m/s] in the feet's heading frame, omega [rad/s]
    - {t: 0.0, vx: 0.25, vy: 0.0,  omega: 0.0}
    - {t: 3.0, vx: 0.25, vy: 0.0,  omega: 0.15}
    - {t: 6.5, vx: 0.0,  vy: 0.05, omega: 0.0}
    - {t: 9.0, vx: 0.0,  vy: 0.0,  omega: 0.0}
expect:                         # per mode, derived by tools/study/derive_bounds.py over seeds 1-8
  quintic:
    max_torso_error_deg: 0.8      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 9.3     # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 24.7 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.353   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.277  # ankle flexion distance to its limits
  cubic:
    max_torso_error_deg: 0.8      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 9.2     # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 24.2 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.353   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.277  # ankle flexion distance to its limits
