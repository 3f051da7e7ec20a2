# Unknown terrain (issue 30): a step down that the plan does not know (late contact at every step
# from the 5th), its height swept, both modes, sensor-noise seeds 1-4. The floor the robot starts on
# and every planned foothold are raised by the height; the world's floor beyond x = 1.2 m is not.
# The margin per mode: docs/results.md ("The unannounced platform", the step down).
format: wpg-sweep 1
name: unknown_step_down
scenario: ../scenarios/unknown_step_down.yaml
sensors: ../models/lola/sensors.yaml
axes:
  - {name: mode, collocation: [cubic, quintic]}
  - name: height_m
    file: scenario
    paths: {"terrain[0].center[2]": 0.5, "terrain[0].size[2]": 1, "terrain[1].center[2]": 0.5,
            "terrain[1].size[2]": 1, "terrain[1].error[2]": -1, "start.left.z": 1, "start.right.z": 1,
            "steps[0].z": 1, "steps[1].z": 1, "steps[2].z": 1, "steps[3].z": 1, "steps[4].z": 1,
            "steps[5].z": 1, "steps[6].z": 1, "steps[7].z": 1, "steps[8].z": 1, "steps[9].z": 1}
    values: [0.01, 0.02, 0.03, 0.04, 0.05, 0.06]
  - {name: seed, file: sensors, path: "seed", values: [1, 2, 3, 4]}
