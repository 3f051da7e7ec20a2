# The largest sideways push the robot survives in single support (platform), both modes: 0.1 s
# pushes of -150 to 150 N (-15 to 15 N s) along y (+y: towards the swing foot) on the torso.
format: wpg-sweep 1
name: push_platform_lateral
scenario: base/push_platform.yaml
until: 10.0
axes:
  - {name: mode, collocation: [cubic, quintic]}
  - {name: push_y_N, file: scenario, path: "disturbances.pushes[0].force[1]", range: {from: -150, to: 150, count: 11}}
