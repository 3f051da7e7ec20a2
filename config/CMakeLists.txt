# wpg::config — robot parameters and scenarios from YAML (the one place configuration is read).
find_package(yaml-cpp REQUIRED)

add_library(wpg_config src/yaml_config.cpp)
add_library(wpg::config ALIAS wpg_config)
set_target_properties(wpg_config PROPERTIES EXPORT_NAME config OUTPUT_NAME wpg_config)
target_include_directories(wpg_config PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wpg_config PUBLIC wpg::planner PRIVATE yaml-cpp $<BUILD_INTERFACE:wpg_warnings>)

install(TARGETS wpg_config EXPORT wpgTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/wpg DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
