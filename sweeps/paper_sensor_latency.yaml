# The paper's question over the sensor delay (issue 31, item 3): paper-old against paper-new
# (planner/methods.h), the platform walk, the sensor delay 0-8 ms (ticks of 1 ms), paired sensor-
# noise seeds 1-8 in every cell. `wpg study DIR` gives the paired differences per cell, Holm-
# adjusted over the cells (docs/results.md, "The paper's methods over paired seeds").
format: wpg-sweep 1
name: paper_sensor_latency
scenario: ../scenarios/platform_12_5cm.yaml
sensors: ../models/lola/sensors.yaml  # LOLA's, with the delay set by the axis
axes:
  - {name: method, method: [paper-old, paper-new]}
  - {name: sensor_ticks, file: sensors, path: "delay.sensor_ticks", values: [0, 2, 4, 6, 8]}
  - {name: seed, file: sensors, path: "seed", values: [1, 2, 3, 4, 5, 6, 7, 8]}
