# The simulated robot's joint stiffness as shipped (scale 1), for the stiffness axis of
# sweeps/paper_stiffness.yaml, which sets the scale.
format: wpg-model-error 1
joint_stiffness_scale: 1.0
