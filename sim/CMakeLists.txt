# wpg::sim — the MuJoCo simulation of the robot in a scenario's world.
find_package(mujoco REQUIRED)

add_library(wpg_sim src/simulation.cpp)
add_library(wpg::sim ALIAS wpg_sim)
set_target_properties(wpg_sim PROPERTIES EXPORT_NAME sim OUTPUT_NAME wpg_sim)
target_include_directories(wpg_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wpg_sim PUBLIC wpg::planner mujoco::mujoco PRIVATE $<BUILD_INTERFACE:wpg_warnings>)

install(TARGETS wpg_sim EXPORT wpgTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/wpg DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
