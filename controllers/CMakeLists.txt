# wpg::controllers — the simulated stabilisation and inverse kinematics (SIK) layer.
wpg_component(controllers SOURCES src/inverse_kinematics.cpp src/stabilizer.cpp src/closed_loop.cpp PUBLIC wpg::sim wpg::planner)
