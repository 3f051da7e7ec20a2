# wpg::controllers — the stabilisation and inverse kinematics (SIK) layer as it runs on the robot:
# sensor readings in, joint targets out. It depends on the planner and on MuJoCo (for its own
# nominal model), never on wpg::sim (checked at configure time, top-level CMakeLists.txt).
find_package(Threads REQUIRED)
wpg_component(controllers SOURCES src/robot_model.cpp src/state_estimator.cpp src/control_laws.cpp
              src/stabilizer.cpp src/inverse_kinematics.cpp src/walking_controller.cpp
              src/online_planner.cpp src/trip_stop.cpp
              PUBLIC wpg::planner mujoco::mujoco Threads::Threads PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(wpg_controllers PRIVATE WPG_MUJOCO_VERSION_NUMBER=${WPG_MUJOCO_VERSION_NUMBER})

# The SIK's parameter structs alone (no MuJoCo), for config/.
add_library(wpg_controller_parameters INTERFACE)
add_library(wpg::controller_parameters ALIAS wpg_controller_parameters)
set_target_properties(wpg_controller_parameters PROPERTIES EXPORT_NAME controller_parameters)
target_include_directories(wpg_controller_parameters INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
install(TARGETS wpg_controller_parameters EXPORT wpg_configTargets)
