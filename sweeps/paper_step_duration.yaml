# The paper's question over the step duration (issue 31, item 3): paper-old against paper-new
# (planner/methods.h), ten straight steps of 0.3 m on flat ground, every step 0.6-1.2 s, paired
# sensor-noise seeds 1-8 in every cell. `wpg study DIR` gives the paired differences per cell, Holm-
# adjusted over the cells (docs/results.md, "The paper's methods over paired seeds").
format: wpg-sweep 1
name: paper_step_duration
scenario: ../scenarios/flat_10_steps.yaml
sensors: ../models/lola/sensors.yaml
axes:
  - {name: method, method: [paper-old, paper-new]}
  - {name: step_s, file: scenario, path: "steps[*].duration", values: [0.6, 0.8, 1.0, 1.2]}
  - {name: seed, file: sensors, path: "seed", values: [1, 2, 3, 4, 5, 6, 7, 8]}
