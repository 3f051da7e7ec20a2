# The paper's question over the platform height (issue 31, item 3): paper-old against paper-new
# (planner/methods.h), the platform walk, the platform and the footholds on it 0-15 cm high (a box
# 0.30 m tall whose top is at the height: at 0 it lies flush with the floor, the walk flat), paired
# sensor-noise seeds 1-8 in every cell. `wpg study DIR` gives the paired differences per
# cell, Holm-adjusted over the cells (docs/results.md, "The paper's methods over paired seeds").
format: wpg-sweep 1
name: paper_platform_height
scenario: ../scenarios/platform_12_5cm.yaml
sensors: ../models/lola/sensors.yaml
axes:
  - {name: method, method: [paper-old, paper-new]}
  - name: height_m
    file: scenario
    paths: {"terrain[0].size[2]": [0, 0.30], "terrain[0].center[2]": [1, -0.15], "steps[4].z": 1, "steps[5].z": 1,
            "steps[6].z": 1, "steps[7].z": 1, "steps[8].z": 1}
    values: [0.0, 0.025, 0.05, 0.10, 0.125, 0.15]
  - {name: seed, file: sensors, path: "seed", values: [1, 2, 3, 4, 5, 6, 7, 8]}
