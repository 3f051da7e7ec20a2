# Sole pads (issue 29): flat_10_steps on elastomer pads derived from their modulus, thickness (10 mm)
# and loss factor (sim::SolePads), against the MJCF's lumped contact alone (modulus 0): soft, medium
# and firm (LOLA's) closed-cell sponge, over elastomers' loss factors. Stiffer or more damped pads
# are refused for the 1 ms step (Simulation::setSolePads). The results: docs/results.md, "Sole pads".
format: wpg-sweep 1
name: sole_pads
scenario: ../scenarios/flat_10_steps.yaml
sensors: ../models/lola/sensors.yaml  # LOLA's, with the pads set by the axes
axes:
  - {name: mode, collocation: [cubic, quintic]}
  - {name: modulus, file: sensors, path: "sole_pads.modulus", values: [0, 1.0e5, 2.0e5, 4.0e5]}
  - {name: loss_factor, file: sensors, path: "sole_pads.loss_factor", values: [0.1, 0.2, 0.3]}
