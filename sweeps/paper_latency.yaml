# The paper's question over latency (issue 31, item 3): the paper's previous method against its new
# one (planner/methods.h) on the platform, the actuator delay from 0 to 8 ms (ticks of 1 ms), paired
# sensor-noise seeds 1-8 in every cell. `wpg study DIR` gives the paired differences per cell, Holm-
# adjusted over the cells (docs/results.md, "The paper's methods over paired seeds").
format: wpg-sweep 1
name: paper_latency
scenario: ../scenarios/platform_12_5cm.yaml
sensors: ../models/lola/sensors.yaml  # LOLA's, with the delay set by the axis
axes:
  - {name: method, method: [paper-old, paper-new]}
  - {name: actuator_ticks, file: sensors, path: "delay.actuator_ticks", values: [0, 2, 4, 6, 8]}
  - {name: seed, file: sensors, path: "seed", values: [1, 2, 3, 4, 5, 6, 7, 8]}
