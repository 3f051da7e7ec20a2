# The base of the push sweeps: six steps on flat ground and one push on the torso during the
# second step's single support (t = 1.5 s), of zero force until an axis sets it.
format: wpg-scenario 1
name: push_flat
description: flat walking with one push on the torso in single support (set by the sweep)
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
  pushes:
    - {t: 1.5, duration: 0.1, body: torso, force: [0.0, 0.0, 0.0]}
