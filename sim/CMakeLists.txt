# wpg::sim — the MuJoCo simulation of the robot in a scenario's world.
find_package(mujoco REQUIRED)
wpg_component(sim SOURCES src/simulation.cpp PUBLIC wpg::planner mujoco::mujoco)
