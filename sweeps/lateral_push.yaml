# The largest sideways push the robot survives in single support, cubic against quintic:
# 0.1 s pushes of 0 to 150 N (0 to 15 N s) on the torso at 1.5 s, both collocation modes.
format: wpg-sweep 1
name: lateral_push
scenario: base/push_flat.yaml
until: 6.0                   # plan time of every run, s (the push at 1.5 s, then 4.5 s to fall or not)
axes:
  - {name: mode, collocation: [cubic, quintic]}
  - {name: push_y_N, file: scenario, path: "disturbances.pushes[0].force[1]", range: {from: 0, to: 150, count: 6}}
