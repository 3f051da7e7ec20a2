# A fall map over the platform's height and the step duration (issue 15): the paper's platform walk
# with the box and the footholds on it raised or lowered together, every step as long as the axis
# says, both modes, the whole walk.
format: wpg-sweep 1
name: platform_height_duration
scenario: ../scenarios/platform_12_5cm.yaml
axes:
  - {name: mode, collocation: [cubic, quintic]}
  - name: height_m
    file: scenario
    paths: {"terrain[0].size[2]": 1, "terrain[0].center[2]": 0.5, "steps[4].z": 1, "steps[5].z": 1,
            "steps[6].z": 1, "steps[7].z": 1, "steps[8].z": 1}
    values: [0.05, 0.10, 0.15, 0.20]
  - {name: step_s, file: scenario, path: "steps[*].duration", values: [0.6, 0.7, 0.8, 1.0]}
