# wpg::config — robot parameters and scenarios from YAML (the one place configuration is read).
find_package(yaml-cpp REQUIRED)
wpg_component(config SOURCES src/yaml_config.cpp PUBLIC wpg::planner PRIVATE yaml-cpp)
