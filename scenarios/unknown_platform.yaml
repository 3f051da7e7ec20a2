# Unknown terrain (issue 30): flat_10_steps into the paper's 12.5 cm platform from x = 1.2 m, which
# the plan does not know (planned flush with the floor; its error: lifts it). The 5th step's foot
# runs into its riser mid-swing: the SIK steps it over onto the platform where the plan had its
# foothold, stops the walk and stands, one foot up (controllers/trip_stop.h, docs/robot.md); then it
# walks on, the rest of the walk planned from standing with the platform where the foot found it:
# along the top and down its far edge (WalkingController::walkOn).
format: wpg-scenario 1
name: unknown_platform
description: ten steps into a 12.5 cm platform the plan does not know; the robot steps onto it, stops, and walks on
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
  - {name: platform, center: [1.8, 0.0, -0.0625], size: [1.2, 1.2, 0.125], error: [0, 0, 0.125]}
expect:                         # per mode, derived by tools/study/derive_bounds.py over seeds 1-8 for the walk on;
                                #   where the bound of the walk that stood still holds, that one is kept
  quintic:
    max_torso_error_deg: 2.8      # |roll| and |pitch| of the IMU vs the plan (the standing walk's bound, kept: 2.55 at most over seeds 1-24)
    max_landing_error_mm: 18      # a landed foot vs the step as planned, from the other sole (re-derived with swing_aim stance_yaw, 2026-12-25: 13.8 at most over seeds 1-8, 15.75 over 1-24)
    max_zmp_tracking_rms_mm: 50.7 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.345   # knee flexion distance to its limits (the standing walk's, kept: 0.442 at least)
    min_ankle_reserve_rad: 0.014  # ankle flexion distance to its limits
    max_stops: 1                  # expected: the walk stops at a blocked foot
  cubic:
    max_torso_error_deg: 2.7      # |roll| and |pitch| of the IMU vs the plan (the standing walk's bound, kept: 2.49 at most over seeds 1-24)
    max_landing_error_mm: 19.3    # a landed foot vs the step as planned, from the other sole (re-derived with swing_aim stance_yaw, 2026-12-25: 14.8 at most over seeds 1-8 and 1-24)
    max_zmp_tracking_rms_mm: 50.3 # measured (F/T) vs planned ZMP, each in its support's frame, while walking
    min_knee_reserve_rad: 0.345   # knee flexion distance to its limits (the standing walk's, kept: 0.442 at least)
    min_ankle_reserve_rad: 0.014  # ankle flexion distance to its limits
    max_stops: 1                  # expected: the walk stops at a blocked foot
