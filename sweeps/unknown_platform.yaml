# Unknown terrain (issue 30): a platform across the walk that the plan does not know, its height
# swept, both modes, sensor-noise seeds 1-4. The foot that runs into its riser steps over it onto
# the top and the robot stands (controllers/trip_stop.h, its lift 16 cm). Where that holds, per mode:
# docs/results.md ("The unannounced platform").
format: wpg-sweep 1
name: unknown_platform
scenario: ../scenarios/unknown_platform.yaml
sensors: ../models/lola/sensors.yaml
axes:
  - {name: mode, collocation: [cubic, quintic]}
  - name: height_m
    file: scenario
    paths: {"terrain[0].center[2]": -0.5, "terrain[0].size[2]": 1, "terrain[0].error[2]": 1}
    values: [0.05, 0.08, 0.10, 0.125, 0.15, 0.18]
  - {name: seed, file: sensors, path: "seed", values: [1, 2, 3, 4]}
