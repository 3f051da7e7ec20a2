# The largest push forward and backward the robot survives in single support (flat), both modes:
# 0.1 s pushes of -200 to 200 N (-20 to 20 N s) along x on the torso.
format: wpg-sweep 1
name: push_flat_sagittal
scenario: base/push_flat.yaml
until: 6.0
axes:
  - {name: mode, collocation: [cubic, quintic]}
  - {name: push_x_N, file: scenario, path: "disturbances.pushes[0].force[0]", range: {from: -200, to: 200, count: 9}}
