# wpg::config — robot parameters, scenarios and controller gains from YAML (the one place configuration is read).
find_package(yaml-cpp REQUIRED)
wpg_component(config SOURCES src/yaml_config.cpp PUBLIC wpg::planner wpg::controllers PRIVATE yaml-cpp)
