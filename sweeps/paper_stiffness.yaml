# The paper's question over the joint stiffness (issue 31, item 3): paper-old against paper-new
# (planner/methods.h), the platform walk, the series-elastic joints' stiffness scaled 0.33-4x,
# paired sensor-noise seeds 1-8 in every cell. `wpg study DIR` gives the paired differences per
# cell, Holm-adjusted over the cells (docs/results.md, "The paper's methods over paired seeds").
format: wpg-sweep 1
name: paper_stiffness
scenario: ../scenarios/platform_12_5cm.yaml
sensors: ../models/lola/sensors.yaml
model_error: study/stiffness_1.yaml
axes:
  - {name: method, method: [paper-old, paper-new]}
  - {name: stiffness_scale, file: model_error, path: "joint_stiffness_scale", values: [0.33, 0.5, 1, 2, 4]}
  - {name: seed, file: sensors, path: "seed", values: [1, 2, 3, 4, 5, 6, 7, 8]}
