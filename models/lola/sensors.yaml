# LOLA's sensors as the simulation delivers them to the controller (sim/sensor_model.h) and its leg
# drives as the simulation runs them (drives:, sim::DriveParameters), SI units.
# `wpg sim|compare|report --sensors lola` (the default) reads this file; `--sensors ideal` is the
# same without noise, bias, offset, quantisation, filter and delay, with ideal drives; `--sensors FILE` another such file.
# The values are of the class of sensors LOLA carries (tactical-grade IMU, custom 6-axis F/T
# sensors in the feet, absolute joint encoders), taken from data sheets of that class as cited;
# where no data sheet gives a number it says "estimate".
format: wpg-sensors 1
seed: 1                      # of the noise generator: the same seed gives the same run

encoders:                    # link-side absolute encoders
  resolution: 4.79e-5        # one count of a 17-bit absolute encoder, 2 pi / 2^17 rad
                             #   (17-bit is the usual grade of absolute rotary encoders for robot joints)
  noise: 1.0e-5              # rad, white, below one count (estimate: read-head jitter)
  rate_noise: 2.0e-3         # rad/s, white: the drive's velocity signal, differentiated and filtered (estimate)
  offset: 1.0e-4             # rad (0.006 deg) std per joint, drawn per run: the zero left after calibration
                             #   (estimate: the joints are zeroed against a fixture to about 2 counts)

imu:                         # tactical-grade IMU with its own attitude filter. Reference point, one grade
                             #   lower: the Xsens MTi-1 data sheet (industrial MEMS) gives a gyro noise density
                             #   of 0.007 deg/s/sqrt(Hz), a bias instability of 10 deg/h and an accelerometer
                             #   noise density of 120 micro-g/sqrt(Hz); tactical grade is 3-5x better in noise
                             #   and about 10x in bias stability
  attitude_noise: 2.0e-4     # rad (0.011 deg), white per axis: roll/pitch output noise (estimate of
                             #   the order of tactical-grade attitude outputs, 0.01 deg)
  # The three tilt errors below tilt the estimated vertical by about 0.1 deg: the leg odometry's height
  #   climbs or sinks by tens of centimetres on a long walk (the stabiliser takes its heights from the
  #   estimated soles, so that drift does not reach the robot: docs/results.md, "Verdicts").
  attitude_bias: 8.7e-4      # rad (0.05 deg) std of roll and pitch, drawn per run (estimate: the MTi-1 data sheet
                             #   gives 0.5 deg static roll/pitch, tactical grade about 10x better)
  attitude_bias_walk: 2.0e-5 # rad/sqrt(s): random walk of the roll/pitch bias, 0.05 deg in 30 min (estimate)
  misalignment: 8.7e-4       # rad std per axis, drawn per run: the IMU's mounting against the torso after
                             #   calibration (estimate)
  gyro_noise: 8.0e-4         # rad/s: rate noise density 0.002 deg/s/sqrt(Hz) over 500 Hz
                             #   (tactical-grade data sheets give 0.002-0.003 deg/s/sqrt(Hz))
  gyro_bias_walk: 3.0e-6     # rad/s/sqrt(s): bias random walk, a few deg/h after a minute
                             #   (tactical grade: bias instability of 0.5-1 deg/h)
  accelerometer_noise: 5.5e-3  # m/s^2: 25 micro-g/sqrt(Hz) over 500 Hz (tactical-grade data sheets: 15-30)
  accelerometer_bias: 9.8e-3 # m/s^2 (1 mg) std per axis, drawn per run: tactical-grade turn-on bias
                             #   repeatability of about 1 mg (data sheets of the class: 0.5-2 mg)

force_torque:                # custom 6-axis F/T sensor in each foot, about 80 mm across
  force_noise: 0.5           # N, white per axis (estimate: commercial sensors of that size and a ~2 kN
                             #   range resolve a fraction of a newton; no single data sheet behind it)
  torque_noise: 0.02         # N m, white per axis (estimate, same class: about 1/100 N m)
  force_offset: 2.0          # N std per axis, drawn per run: the zero left after taring with the feet in the
                             #   air (estimate: 0.1 % of a 2 kN range)
  torque_offset: 0.1         # N m std per axis, drawn per run (estimate, same: 0.1 % of a 100 N m range)
  force_drift: 0.1           # N/sqrt(s): the zero wanders by 0.8 N in a minute, 4 N in 30 min (estimate:
                             #   strain-gauge sensors drift with temperature, 0.1-0.5 % of range per 10 K)
  torque_drift: 5.0e-3       # N m/sqrt(s): 0.04 N m in a minute, 0.2 N m in 30 min (estimate, same)
  cutoff: 200.0              # Hz: first-order low-pass of the sensor's electronics (estimate; such
                             #   amplifiers offer a few hundred Hz)

contact_switches:            # four binary switches at the sole's corners
  force: 10.0                # N: a switch closes above this normal force at its corner (estimate)

delay:                       # transport delay in control ticks (1 ms), on top of the loop's own tick:
                             #   a reading shows the state one tick before the targets it leads to
                             #   act (sim/closed_loop.h). LOLA's I/O latency is below 1 ms (Sygulla
                             #   et al., EtherCAT): that one tick, so no more here.
  sensor_ticks: 0            # readings this many ticks older
  actuator_ticks: 0          # targets this many ticks later

drives:                      # the series-elastic leg drives (lola_elastic.xml; the rigid model has no drive
                             #   model). Brushless motor, harmonic drive gear (knee and ankle: a roller screw and
                             #   a slider crank besides); values at the link
  coulomb_friction: 4.0      # N m: dry friction of the gear, on the motor side (estimate: the starting torque of
                             #   a size-25 harmonic drive of ratio 100 is a few 0.01 N m at its input, some N m
                             #   at its output)
  viscous_friction: 2.0      # N m s/rad (estimate: of the same catalogue class, the no-load running torque
                             #   growing with speed)
  backlash: 2.9e-4           # rad (1 arcmin) of play in the spring (harmonic drives: lost motion of 1 arcmin
                             #   and less by catalogue; estimate for the screws)
  no_load_speed: 9.0         # rad/s at the link: the motor's voltage limit (estimate: LOLA's fastest joints
                             #   move at 6-8 rad/s)
  corner_speed: 5.0          # rad/s: the peak torque up to this speed, then falling linearly to 0 at
                             #   no_load_speed (estimate)
  velocity_feedforward: 0.0  # share of the targets' rate in the servos' speed reference (estimate): 0, the
                             #   velocity loop damps the motor's motion inside the actuator's force range (a PD
                             #   servo with the derivative on the measurement). The targets' unfiltered rate fed
                             #   forward (1, a cascaded servo's structure) kicks the motors with the controller's
                             #   corrections: less latency tolerated and the 200-step walk falls at 125 s
                             #   (docs/results.md, "Latency")

sole_pads:                   # elastomer pads under the soles (sim::SolePads: spring E A / h, damper eta k / omega per
                             #   segment, under it a plate on the sole's contact; derivation: docs/results.md, "Sole pads").
                             #   Standing, the heel pads compress by 0.19 mm; 0: the plates locked, the contact alone
  modulus: 4.0e5             # Pa: a firm closed-cell sponge (ASTM D1056 grade 4: 90-117 kPa at 25 % compression,
                             #   about 4e5 Pa secant; estimate). Solid rubber of Shore 60A (about 4e6) is too stiff
                             #   for the 1 ms step on these plates (setSolePads refuses it)
  thickness: 0.01            # m (estimate)
  loss_factor: 0.2           # eta of a sponge rubber (estimate: elastomers 0.1-0.3; damping compounds up to 1)
