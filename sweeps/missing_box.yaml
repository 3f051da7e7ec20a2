# Unknown terrain (issue 30): a box under one foot that the plan has and the world does not (late
# contact: the foot lands that much lower), its height swept, both modes, sensor-noise seeds 1-8.
# The margin per mode is in docs/results.md ("Unknown terrain").
format: wpg-sweep 1
name: missing_box
scenario: ../scenarios/missing_box.yaml
sensors: ../models/lola/sensors.yaml
axes:
  - {name: mode, collocation: [cubic, quintic]}
  - name: height_m
    file: scenario
    paths: {"terrain[0].center[2]": 0.5, "terrain[0].size[2]": 1, "terrain[0].error[2]": -1, "steps[3].z": 1}
    values: [0.01, 0.02, 0.03, 0.04, 0.05, 0.06]
  - {name: seed, file: sensors, path: "seed", values: [1, 2, 3, 4, 5, 6, 7, 8]}
