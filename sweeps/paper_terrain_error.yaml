# The paper's question over the terrain error (issue 31, item 3): paper-old against paper-new
# (planner/methods.h), the platform walk, the platform really 3 cm lower to 3 cm higher than
# planned, paired sensor-noise seeds 1-8 in every cell. `wpg study DIR` gives the paired differences
# per cell, Holm-adjusted over the cells (docs/results.md, "The paper's methods over paired seeds").
format: wpg-sweep 1
name: paper_terrain_error
scenario: ../scenarios/platform_12_5cm.yaml
sensors: ../models/lola/sensors.yaml
axes:
  - {name: method, method: [paper-old, paper-new]}
  - {name: error_m, file: scenario, path: "terrain[0].error[2]", values: [-0.03, -0.015, 0, 0.015, 0.03]}
  - {name: seed, file: sensors, path: "seed", values: [1, 2, 3, 4, 5, 6, 7, 8]}
