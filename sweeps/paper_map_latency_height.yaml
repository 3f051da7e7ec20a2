# The paper's question over two axes at once (issue 31, item 3): paper-old against paper-new
# (planner/methods.h), the platform walk over the actuator delay (0, 4, 8 ms: the largest effect
# found) and the platform height (5, 10, 15 cm: the paper's own variable), the map of where the new
# method helps, paired sensor-noise seeds 1-8 in every cell. `wpg study DIR` gives the paired
# differences per cell, Holm-adjusted over the cells (docs/results.md, "The paper's methods over
# paired seeds").
format: wpg-sweep 1
name: paper_map_latency_height
scenario: ../scenarios/platform_12_5cm.yaml
sensors: ../models/lola/sensors.yaml
axes:
  - {name: method, method: [paper-old, paper-new]}
  - {name: actuator_ticks, file: sensors, path: "delay.actuator_ticks", values: [0, 4, 8]}
  - name: height_m
    file: scenario
    paths: {"terrain[0].size[2]": 1, "terrain[0].center[2]": 0.5, "steps[4].z": 1, "steps[5].z": 1,
            "steps[6].z": 1, "steps[7].z": 1, "steps[8].z": 1}
    values: [0.05, 0.10, 0.15]
  - {name: seed, file: sensors, path: "seed", values: [1, 2, 3, 4, 5, 6, 7, 8]}
