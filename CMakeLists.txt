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
option(WPG_BUILD_TESTS "Build the GoogleTest suites" ON)
option(WPG_BUILD_BENCHMARKS "Build the Google Benchmark programs in tests/bench" ON)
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
include(cmake/WpgMuJoCo.cmake)

add_subdirectory(planner)
add_subdirectory(controllers)
add_subdirectory(sim)
add_subdirectory(config)
add_subdirectory(tools/cli)

# The arrows point one way: the controller never links the simulation, config/ never links MuJoCo.
include(cmake/WpgDependencies.cmake)
wpg_forbid_dependency(wpg_controllers wpg_sim wpg_render)
wpg_forbid_dependency(wpg_config wpg_sim wpg_render wpg_controllers mujoco::mujoco)

if(WPG_BUILD_TESTS OR WPG_BUILD_BENCHMARKS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Exported package: find_package(wpg) gives wpg::planner.
install(EXPORT wpgTargets NAMESPACE wpg:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wpg)
configure_package_config_file(cmake/wpgConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/wpgConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wpg)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/wpgConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/wpgConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/wpgConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wpg)
