# wpg::config — robot parameters, scenarios, controller gains and sensor models from YAML (the one
# place configuration is read), into the parameter structs of the other components (their
# MuJoCo-free headers only).
find_package(yaml-cpp REQUIRED)
wpg_component(config SOURCES src/yaml_config.cpp src/sweep.cpp
              PUBLIC wpg::planner wpg::controller_parameters wpg::sim_parameters PRIVATE yaml-cpp)
