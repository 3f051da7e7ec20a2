# Disturbances the planner and the controller do not know (issue 15): six steps on flat ground, a
# sideways push on the torso in single support (5 N s), a dropout of the left F/T sensor, an IMU
# bias step, and a patch of low friction under the fourth foothold. `wpg sim` reports each and
# whether the robot recovered.
format: wpg-scenario 1
name: push_recovery
description: flat walking with a push, an F/T dropout, an IMU bias step and a low-friction patch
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
  - {side: left,  x: 1.35, y: 0.10,  duration: 0.8}
disturbances:
  pushes:                    # plan time t, s; force in the scenario's frame, N, at the body's CoM
    - {t: 1.5, duration: 0.1, body: torso, force: [0.0, 50.0, 0.0]}
  ft_dropouts:               # the foot's F/T reads zero for `duration` s
    - {t: 2.5, duration: 0.2, foot: left}
  imu_bias_steps:            # from t on: gyro [rad/s] and attitude [rad] biased
    - {t: 3.0, gyro: [0.0, 0.0, 0.01], attitude: [0.005, 0.0, 0.0]}
  friction_patches:          # a 2 mm sheet on the floor: centre, size [m], sliding friction (floor: 1)
    - {name: ice, center: [1.05, 0.10], size: [0.4, 0.3], friction: 0.3}
expect:                         # per mode, derived by tools/study/derive_bounds.py over seeds 1-8
  quintic:
    max_torso_error_deg: 1.8      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 15.6    # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 48.3 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.347   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.255  # ankle flexion distance to its limits
  cubic:
    max_torso_error_deg: 1.9      # |roll| and |pitch| of the IMU vs the plan
    max_landing_error_mm: 11.1    # a landed foot vs the step as planned, from the other sole
    max_zmp_tracking_rms_mm: 50.5 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.348   # knee flexion distance to its limits
    min_ankle_reserve_rad: 0.254  # ankle flexion distance to its limits
