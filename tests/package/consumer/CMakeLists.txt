# A project outside the wpg tree that uses the installed package.
#   default: find_package(wpg) with every component; links the planner, the simulation, config and
#            the renderer.
#   -DPLANNER_ONLY=ON: find_package(wpg COMPONENTS planner), which must need Eigen alone: no
#            MuJoCo, yaml-cpp or other component may have been loaded.
cmake_minimum_required(VERSION 3.25)
project(wpg_consumer LANGUAGES CXX)
option(PLANNER_ONLY "Ask for the planner component alone" OFF)
if(PLANNER_ONLY)
  find_package(wpg 0.1 REQUIRED COMPONENTS planner)
  foreach(target mujoco::mujoco yaml-cpp wpg::controllers wpg::sim wpg::config wpg::render)
    if(TARGET ${target})
      message(FATAL_ERROR "find_package(wpg COMPONENTS planner) loaded ${target}")
    endif()
  endforeach()
else()
  find_package(wpg 0.1 REQUIRED)
  add_executable(wpg_full_consumer full_consumer.cpp)
  target_link_libraries(wpg_full_consumer PRIVATE wpg::sim wpg::config wpg::render)
endif()
add_executable(wpg_consumer main.cpp)
target_link_libraries(wpg_consumer PRIVATE wpg::planner)
