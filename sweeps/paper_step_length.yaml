# The paper's question over the step length (issue 31, item 3): paper-old against paper-new
# (planner/methods.h), ten straight steps on flat ground, 0.8 s each, the step length 0.2-0.35 m
# (every foothold scaled), paired sensor-noise seeds 1-8 in every cell. `wpg study DIR` gives the
# paired differences per cell, Holm-adjusted over the cells (docs/results.md, "The paper's methods
# over paired seeds").
format: wpg-sweep 1
name: paper_step_length
scenario: ../scenarios/flat_10_steps.yaml
sensors: ../models/lola/sensors.yaml
axes:
  - {name: method, method: [paper-old, paper-new]}
  - name: step_m
    file: scenario
    paths: {"steps[0].x": 0.5, "steps[1].x": 1.5, "steps[2].x": 2.5, "steps[3].x": 3.5, "steps[4].x": 4.5,
            "steps[5].x": 5.5, "steps[6].x": 6.5, "steps[7].x": 7.5, "steps[8].x": 8.5, "steps[9].x": 9.0}
    values: [0.2, 0.25, 0.3, 0.35]  # the swing foot travels twice this: up to 0.7 m, the paper's longest
  - {name: seed, file: sensors, path: "seed", values: [1, 2, 3, 4, 5, 6, 7, 8]}
