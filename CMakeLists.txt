cmake_minimum_required(VERSION 3.25)
project(wpg VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Walking-pattern generation by quintic spline collocation, closed-loop in MuJoCo")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(WPG_WERROR "Treat compiler warnings as errors" OFF)
# The build in components (docs/building.md). The planner needs Eigen alone; the simulator adds
# MuJoCo (and config/ with yaml-cpp), the renderer the GL and stb headers, the command line both.
option(WPG_BUILD_SIM "Build the controller (SIK), the MuJoCo simulation and config/ (needs MuJoCo, yaml-cpp)" ON)
option(WPG_BUILD_RENDER "Build headless rendering, wpg::render (needs WPG_BUILD_SIM; EGL, OSMesa, stb headers)" ON)
option(WPG_BUILD_CLI "Build the wpg command (needs WPG_BUILD_SIM and WPG_BUILD_RENDER; CLI11)" ON)
option(WPG_BUILD_PYTHON "Build the Python package's extension wpg._wpg (needs WPG_BUILD_SIM; pybind11; pip install . sets it)" OFF)
option(WPG_BUILD_TESTS "Build the GoogleTest suites of the components built" ON)
option(WPG_BUILD_BENCHMARKS "Build the Google Benchmark programs in tests/bench of the components built" ON)
if(WPG_BUILD_RENDER AND NOT WPG_BUILD_SIM)
  message(FATAL_ERROR "WPG_BUILD_RENDER=ON needs WPG_BUILD_SIM=ON (it renders a simulation); set both, or "
                      "-DWPG_BUILD_RENDER=OFF")
endif()
if(WPG_BUILD_CLI AND NOT (WPG_BUILD_SIM AND WPG_BUILD_RENDER))
  message(FATAL_ERROR "WPG_BUILD_CLI=ON needs WPG_BUILD_SIM=ON and WPG_BUILD_RENDER=ON (wpg simulates and "
                      "renders); set them, or -DWPG_BUILD_CLI=OFF")
endif()
if(WPG_BUILD_PYTHON AND NOT WPG_BUILD_SIM)
  message(FATAL_ERROR "WPG_BUILD_PYTHON=ON needs WPG_BUILD_SIM=ON (the package simulates)")
endif()
# Position-independent code everywhere: the same objects serve the executables and the Python
# extension (and a compiler cache gives the second build for free).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# A compiler cache when there is one: the package's build (pip install ., its own build folder)
# and the build tree then compile each object once.
find_program(WPG_CCACHE ccache)
if(WPG_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${WPG_CCACHE})
endif()
# config/ (yaml-cpp) turns files into the parameter structs of the others: built with the simulator
# or the command line, the two that read files.
if(WPG_BUILD_SIM OR WPG_BUILD_CLI)
  set(WPG_BUILD_CONFIG ON)
else()
  set(WPG_BUILD_CONFIG OFF)
endif()
option(WPG_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (tools/test --sanitize)" OFF)
if(WPG_SANITIZE)
  # Every target, the project's and the tests'; a UB report stops the program (the tests fail).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings for the project's own targets only.
add_library(wpg_warnings INTERFACE)
target_compile_options(wpg_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${WPG_WERROR}>:-Werror>)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(cmake/WpgComponent.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
set(WPG_COMPONENTS base planner)
add_subdirectory(base)
add_subdirectory(planner)
if(WPG_BUILD_SIM)
  include(cmake/WpgMuJoCo.cmake)
  add_subdirectory(controllers)
  add_subdirectory(sim)
  list(APPEND WPG_COMPONENTS controllers sim)
endif()
if(WPG_BUILD_CONFIG)
  add_subdirectory(config)
  list(APPEND WPG_COMPONENTS config)
endif()
if(WPG_BUILD_RENDER)
  list(APPEND WPG_COMPONENTS render)  # defined in sim/CMakeLists.txt
endif()
if(WPG_BUILD_CLI)
  add_subdirectory(tools/cli)
endif()
if(WPG_BUILD_PYTHON)
  add_subdirectory(python)
endif()
message(STATUS "wpg: building ${WPG_COMPONENTS}; the wpg command: ${WPG_BUILD_CLI}; tests: ${WPG_BUILD_TESTS}; "
               "benchmarks: ${WPG_BUILD_BENCHMARKS}")

# The arrows point one way: the planner links Eigen alone, the controller never links the
# simulation, config/ never links MuJoCo.
include(cmake/WpgDependencies.cmake)
wpg_forbid_dependency(wpg_planner mujoco::mujoco yaml-cpp wpg_controllers wpg_sim wpg_config)
if(WPG_BUILD_SIM)
  wpg_forbid_dependency(wpg_controllers wpg_sim wpg_render)
  wpg_forbid_dependency(wpg_config wpg_sim wpg_render wpg_controllers mujoco::mujoco)
endif()

if(WPG_BUILD_TESTS OR WPG_BUILD_BENCHMARKS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The exported package, one export set per component (cmake/wpgConfig.cmake.in):
# find_package(wpg COMPONENTS planner) needs Eigen alone.
foreach(component IN ITEMS planner controllers sim config render)
  if(component IN_LIST WPG_COMPONENTS)
    install(EXPORT wpg_${component}Targets NAMESPACE wpg:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wpg)
  endif()
endforeach()
configure_package_config_file(cmake/wpgConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/wpgConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wpg)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/wpgConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/wpgConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/wpgConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wpg)
