# Gains and limits of the simulated SIK layer (controllers/), SI units: m, kg, s, rad, N.
# Read by `wpg sim` / `wpg compare` / `wpg report` (option --controller) and the closed-loop tests.
format: wpg-controller 1

ik:                          # resolved-rate inverse kinematics on the commanded configuration
  foot_gain: 200.0           # feedback on the foot pose error, 1/s
  com_gain: 200.0            # feedback on the CoM error, 1/s
  torso_gain: 30.0           # feedback on the torso orientation error, 1/s
  damping: 0.02              # damped least squares: lambda^2 added to J J^T (dimensionless, tasks scaled)
  posture_gain: 2.0          # null space: pull towards the home posture, 1/s
  limit_gain: 1.0            # null space: push away from a joint limit, rate at the limit, rad/s
  limit_margin: 0.1          # distance to a limit where that push starts, rad
  arm_momentum_gain: 0.5     # null space: share of the vertical angular momentum the arms cancel (0: off)
  arm_regularisation: 0.01   # keeps the arm rates bounded when the arms have little leverage, (N m s)^2

stabilizer:                  # ZMP force feedback (controllers/stabilizer.h)
  enabled: true              # false: the plan is replayed through the IK without any feedback
  torso_tilt_gain: 0.1       # desired ZMP shift per torso tilt error (IMU vs plan), m/rad
  torso_rate_gain: 0.02      # desired ZMP shift per torso tilt rate (IMU gyro), m s/rad
  max_zmp_shift: 0.05        # bound of that shift, m
  admittance: 0.002          # foot rotation rate per ankle torque error, rad/(N m s)
  admittance_leak: 0.5       # time constant of the foot rotation's return to the plan, s
  force_gain: 1.0e-4         # double support: foot height rate per normal-force error, m/(N s)
  force_leak: 0.5            # time constant of the height difference's return to the plan, s
  landing_gain: 2.0e-3       # a swing foot loaded before its planned touchdown rises at this rate per N, m/(N s)
  late_contact_depth: 0.04   # a foot that finds no ground at its planned touchdown goes on down at most this far, m
  touchdown_release: 0.1     # a swing foot's early/late offset returns to 0 with this time constant while it descends, s (0: kept until its next contact)
  edge_contact_speed: 0.5    # a swing foot whose plan moves it faster than this horizontally touches on the F/T alone (an edge under
                             #   the sole's middle closes no switch); slower, a switch must close too, m/s (0: always a switch)
  zmp_gain: 1.0              # CoM target rate per ZMP error (measured - planned), 1/s
  com_gain: 4.0              # CoM target rate per CoM error (planned - measured), 1/s; > zmp_gain
  zmp_leak: 1.0              # time constant of the CoM shift's return to the plan, s
  max_rotation: 0.15         # bound of the foot rotation modification, rad
  max_com_shift: 0.05        # bound of the CoM modification, m
  max_height_shift: 0.02     # bound of the feet's height difference in double support, m
  min_load: 50.0             # a foot with less normal force is not force controlled, N
  anchor_time: 0.3           # filter of the re-anchoring of the plan to the real feet (position, yaw), s (0: off)
  swing_anchor_time: 0.2     # a swing foot lets go of that anchor with this time constant, s (0: keeps it)
  anchor_yaw: own            # a foot on the ground turns with its own yaw offset, or (load_weighted) with the feet's load-weighted one (docs/results.md, "A foot's own yaw in the anchor")
  swing_aim: stance_yaw      # a swing foot aims at the planned step turned by the stance foot's yaw offset, or (world) at its foothold in the world (docs/results.md, "The step in the stance foot's frame, shipped")
  ground_deadband: 0.005     # a landed foot whose ground, measured from the other foot, is further off its believed one than this corrects the belief,
                             #   and a swing foot to other ground (other planned height or box) aims at its planned height in the world, m (0: off; controllers::GroundFrame)
  ground_settle_time: 0.05   # ... measured once the landed foot has been in contact and flat this long, s

estimator:                   # state estimation from the sensor readings (controllers/state_estimator.h)
  contact_force: 60.0        # a foot is in contact above this F/T normal force, N (1/10 of the weight)
  switch_force: 20.0         # ... or above this one with a contact switch closed, N
  handover_band: 0.2         # leg odometry from the more loaded foot, blended while the load shares are within 0.5 +- 0.1
  tilt_time: 2.0             # roll/pitch pulled towards levelling the soles of the feet flat on the ground (all
                             #   four switches closed), time constant s (0: the IMU's vertical only; the ground
                             #   under a flat foot is level, as all of wpg's terrain is). It takes the IMU's tilt
                             #   errors out of the leg odometry (docs/results.md, "Verdicts")
  yaw_time: 0.0              # yaw pulled towards keeping the standing feet's, time constant s (0: the IMU's yaw only;
                             #   the stance feet turn a little under their yaw torque, and the IMU's drift is smaller)
  velocity_fusion_time: 0.02 # the base velocity: the IMU's prediction pulled towards the leg odometry's with this time
                             #   constant, s (0: the leg odometry's alone); with no foot in contact the IMU's alone

closed_loop:
  settle_time: 1.5           # blend from the model's home pose to the plan's first pose, s
  hold_time: 1.0             # standing on after the plan's end, s

replanning:                  # the online WPG, when the run replans (events, command, horizon, --replan, a foothold off the plan)
  period: 0.6                # triggered at every step's start and at least this often, s (paper: T_step,min)
  latency: 0.01              # a plan comes into force this long after its trigger, s; its splice lies further ahead
  mode: deterministic        # deterministic (at the latency, reproducible) or asynchronous (when ready, wall clock)
  from_landed_footholds: false # replan when a foot stands where the plan does not have it (unknown terrain), true/false; off: the estimate is not good enough yet (docs/replanning.md)
  min_foothold_correction: 0.005  # ... higher or lower than planned by more than this, m (smaller: the touchdown offset)

trip:                        # a swing foot blocked by an obstacle the plan does not know (controllers/trip_stop.h):
                             #   it steps over it onto its planned foothold, the robot stops there and stands
  enabled: true              # false: not detected
  min_speed: 1.0             # a swing foot moving at least this fast horizontally (mid-swing; a 0.3 m step's
                             #   peaks at 2.1 m/s; a landing foot is slower, its early contact is the stabiliser's), m/s ...
  force: 200.0               # ... trips when its F/T force against that motion exceeds this and its vertical force,
                             #   N (measured: a toe run into a riser at 2.1 m/s reads 223 N at once, 317 N 2 ms later;
                             #   a heel scraping a platform's edge at 1.4 m/s up to 157 N; docs/robot.md) ...
  time: 0.003                # ... for this long (3 control ticks), s
  retreat: 0.03              # the foot backs off this far along that force (away from the obstacle), m ...
  lift: 0.16                 # ... while it rises to this height above its planned foothold (LOLA's highest step), m ...
  lift_time: 0.15            # ... in this time, s
  over_time: 0.25            # then it moves over its foothold in this time, s
  lower_speed: 0.25          # and comes down onto it this fast, m/s (early contact finds a top; slow, so that the
                             #   foot is where its target is when it touches); the CoM stops on its capture point meanwhile
  shift_time: 2.0            # then the CoM moves to the middle of the feet in this time, s; the robot stands
  walk_on: true              # then the rest of the walk is planned from standing where the feet are (the box under the
                             #   stopped foot moved to the height it found, with the later footholds on its top) ...
  walk_on_delay: 0.5         # ... this long after the shift, s ...
  walk_on_blend: 0.5         # ... and the reference blends from the stop's to that plan's start in this time, s

fall:                        # a run has fallen when
  min_pelvis_height: 0.6     # the pelvis is lower than this above the ground, m
  max_tilt: 0.6              # or the torso is tilted further than this from upright, rad

violations:                  # a run that did not fall walked with violations when (besides its expect: bounds)
  range_margin: 0.001        # a joint's link side is further than this beyond its range, rad (the encoders
                             #   resolve 5e-5 rad: a breach well above their noise)
  torque_limit_time: 0.05    # a drive stays at its torque limit longer than this, s (estimate: 50 control
                             #   ticks; a servo saturated that long has lost its position loop)
