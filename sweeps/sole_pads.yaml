# Sole pads (issue 29): flat_10_steps on elastomer pads derived from their modulus, thickness (10 mm)
# and loss factor (sim::SolePads), against the MJCF's contact (modulus 0). A firm sponge (4e5 Pa) and
# solid rubber (4e6 Pa), each from a rubber's loss factor (0.2) to a damping compound's (2).
# The results: docs/results.md, "Sole pads".
format: wpg-sweep 1
name: sole_pads
scenario: ../scenarios/flat_10_steps.yaml
sensors: ../models/lola/sensors.yaml  # LOLA's, with the pads set by the axes
axes:
  - {name: mode, collocation: [cubic, quintic]}
  - {name: modulus, file: sensors, path: "sole_pads.modulus", values: [0, 4.0e5, 4.0e6]}
  - {name: loss_factor, file: sensors, path: "sole_pads.loss_factor", values: [0.2, 0.5, 1.0, 2.0]}
