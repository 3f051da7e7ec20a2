# A fall map: the sideways push's size against when it comes in the gait (the second step's
# single support runs from 1.26 s to 1.9 s, its double support from 1.9 s), both modes.
format: wpg-sweep 1
name: push_phase
scenario: base/push_flat.yaml
until: 6.0
axes:
  - {name: mode, collocation: [cubic, quintic]}
  - {name: push_y_N, file: scenario, path: "disturbances.pushes[0].force[1]", range: {from: 60, to: 120, count: 4}}
  - {name: push_t_s, file: scenario, path: "disturbances.pushes[0].t", range: {from: 1.3, to: 2.0, count: 4}}
