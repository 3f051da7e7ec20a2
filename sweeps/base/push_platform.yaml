# The base of the platform push sweeps: the paper's platform walk (scenarios/platform_12_5cm.yaml)
# with one push on the torso while the robot stands on one foot on the platform, of zero force until
# an axis sets it.
format: wpg-scenario 1
name: push_platform
description: the platform walk with one push on the torso in single support on the platform (set by the sweep)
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
  - {name: platform, center: [1.8, 0.0, 0.0625], size: [1.2, 1.2, 0.125]}
disturbances:
  pushes:                     # in the seventh step's single support (5.67-6.35 s), on the platform
    - {t: 5.9, duration: 0.1, body: torso, force: [0.0, 0.0, 0.0]}
