if(WPG_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# wpg_gtest(<name> LABEL <label> SOURCES ... LIBS ...): a GoogleTest program that knows the
# source tree (WPG_SOURCE_DIR), its tests discovered with the label.
function(wpg_gtest name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main wpg_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE WPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL})
endfunction()

if(WPG_BUILD_TESTS)
  wpg_gtest(wpg_planner_tests LABEL planner LIBS wpg::planner SOURCES
    planner/polynomial_test.cpp
    planner/banded_lu_test.cpp
    planner/block_tridiagonal_test.cpp
    planner/spline_interpolation_test.cpp
    planner/collocation_test.cpp
    planner/foot_motion_test.cpp
    planner/zmp_test.cpp
    planner/torso_motion_test.cpp
    planner/kinematic_limits_test.cpp
    planner/replanning_test.cpp
    planner/online_input_test.cpp
    planner/walking_pattern_test.cpp)

endif()

if(WPG_BUILD_TESTS)
  # The planner alone, built, installed and used with Eigen only (MuJoCo, yaml-cpp, ... hidden).
  if(WPG_MUJOCO_PYTHON)
    get_filename_component(venv_dir ${WPG_MUJOCO_PYTHON} DIRECTORY)
    get_filename_component(venv_dir ${venv_dir} DIRECTORY)
  else()
    set(venv_dir ${PROJECT_SOURCE_DIR}/.venv)
  endif()
  add_test(NAME package.planner_only
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/planner_only.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/planner_only ${venv_dir})
  set_tests_properties(package.planner_only PROPERTIES LABELS package TIMEOUT 600)
endif()

if(WPG_BUILD_TESTS AND WPG_BUILD_CLI)
  # Install the project to a scratch prefix and build a consumer with find_package(wpg).
  add_test(NAME package.find_package_consumer
           COMMAND ${CMAKE_COMMAND}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_check
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/package/check_install.cmake)
  set_tests_properties(package.find_package_consumer PROPERTIES LABELS package TIMEOUT 300)

  # Where CMake finds MuJoCo, and that it takes the pinned version only (cmake/WpgMuJoCo.cmake).
  add_test(NAME package.mujoco_discovery
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/mujoco_discovery
                   -DWHEEL_INCLUDE=${WPG_MUJOCO_INCLUDE_DIR} -DWHEEL_LIBRARY=${WPG_MUJOCO_LIBRARY}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/package/mujoco_discovery.cmake)
  set_tests_properties(package.mujoco_discovery PROPERTIES LABELS package TIMEOUT 300)
endif()

if(WPG_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(WPG_BUILD_TESTS AND WPG_BUILD_CONFIG)
  wpg_gtest(wpg_config_tests LABEL config SOURCES config/yaml_config_test.cpp config/sweep_test.cpp
            scenarios/shipped_scenarios_test.cpp
            LIBS wpg::config wpg::controllers)
  # Seeded random walks over stepping stones (tests/property/): the generator's test, and the
  # planner's property over them (wpg_plan_random_walks): 100 walks in every run, 2000 under the
  # label property-full (tools/test; not the sanitizer run). Failing walks are kept as scenario
  # files in property_failures/ of the build directory.
  wpg_gtest(wpg_property_tests LABEL config SOURCES property/random_walks_test.cpp LIBS wpg::config wpg::planner)
  add_executable(wpg_plan_random_walks property/plan_random_walks.cpp)
  target_include_directories(wpg_plan_random_walks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(wpg_plan_random_walks PRIVATE WPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(wpg_plan_random_walks PRIVATE wpg::config wpg::planner wpg_warnings)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/property_failures)
  foreach(walks 100 2000)
    add_test(NAME property.random_walks_${walks} COMMAND wpg_plan_random_walks ${walks} --keep
                                                        ${CMAKE_CURRENT_BINARY_DIR}/property_failures)
  endforeach()
  set_tests_properties(property.random_walks_100 PROPERTIES LABELS property TIMEOUT 300)
  set_tests_properties(property.random_walks_2000 PROPERTIES LABELS property-full TIMEOUT 900)
endif()

if(WPG_BUILD_TESTS AND WPG_BUILD_CLI)
  # Seeded mutation tests of every file format (tests/fuzz/).
  wpg_gtest(wpg_fuzz_tests LABEL fuzz SOURCES fuzz/config_fuzz_test.cpp LIBS wpg::config wpg::planner)
  add_executable(wpg_cli_fuzz fuzz/cli_fuzz.cpp)
  target_include_directories(wpg_cli_fuzz PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(wpg_cli_fuzz PRIVATE wpg_warnings)
  add_test(NAME fuzz.cli COMMAND wpg_cli_fuzz $<TARGET_FILE:wpg> ${PROJECT_SOURCE_DIR} 40)
  set_tests_properties(fuzz.cli PROPERTIES LABELS "fuzz;cli" TIMEOUT 900)
endif()

if(WPG_BUILD_TESTS AND WPG_BUILD_CLI)
  add_test(NAME cli.plan COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/plan_test.sh $<TARGET_FILE:wpg> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.plan PROPERTIES LABELS cli TIMEOUT 120)
  add_test(NAME cli.render COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_test.sh $<TARGET_FILE:wpg> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.render PROPERTIES LABELS "cli;render" TIMEOUT 300)
  add_library(wpg_other_mujoco SHARED cli/other_mujoco.cpp)
  add_test(NAME cli.mujoco_version COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/mujoco_version_test.sh $<TARGET_FILE:wpg>
                                           ${PROJECT_SOURCE_DIR} $<TARGET_FILE:wpg_other_mujoco>)
  set_tests_properties(cli.mujoco_version PROPERTIES LABELS cli TIMEOUT 60)
  add_test(NAME cli.gl_backends COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/gl_backends_test.sh $<TARGET_FILE:wpg> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.gl_backends PROPERTIES LABELS "cli;render" TIMEOUT 300)
  add_test(NAME cli.compare COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/compare_test.sh $<TARGET_FILE:wpg> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.compare PROPERTIES LABELS cli TIMEOUT 300)
  add_test(NAME cli.study_command COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_command_test.sh $<TARGET_FILE:wpg>
                                          ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.study_command PROPERTIES LABELS cli TIMEOUT 300)
  add_test(NAME cli.check COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_test.sh $<TARGET_FILE:wpg> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.check PROPERTIES LABELS cli TIMEOUT 300)
  add_test(NAME cli.bounds_regression COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bounds_regression_test.sh
                                              $<TARGET_FILE:wpg> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.bounds_regression PROPERTIES LABELS regression TIMEOUT 900)  # not sanitized: 60 runs
  add_test(NAME cli.sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep_test.sh $<TARGET_FILE:wpg> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.sweep PROPERTIES LABELS cli TIMEOUT 300)
  add_test(NAME cluster.slurm_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_test.sh $<TARGET_FILE:wpg> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cluster.slurm_sweep PROPERTIES LABELS cluster TIMEOUT 300 RUN_SERIAL TRUE)
  add_test(NAME cluster.paper_study COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/paper_study_test.sh $<TARGET_FILE:wpg>
                                            ${PROJECT_SOURCE_DIR} --slurm)
  set_tests_properties(cluster.paper_study PROPERTIES LABELS cluster TIMEOUT 300 RUN_SERIAL TRUE)
  add_test(NAME cli.replanning COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/replanning_test.sh $<TARGET_FILE:wpg> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.replanning PROPERTIES LABELS cli TIMEOUT 300)
  add_test(NAME cli.report COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_test.sh $<TARGET_FILE:wpg> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.report PROPERTIES LABELS "cli;report" TIMEOUT 300)
  add_test(NAME cli.log_memory COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/log_memory_test.py
                                      $<TARGET_FILE:wpg> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.log_memory PROPERTIES LABELS cli TIMEOUT 120)
  add_test(NAME cli.faults COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/faults_test.sh $<TARGET_FILE:wpg> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.faults PROPERTIES LABELS "cli;render;report" TIMEOUT 300)
  add_test(NAME cli.scenario_table COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/scenario_table_test.sh $<TARGET_FILE:wpg> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.scenario_table PROPERTIES LABELS "cli;report" TIMEOUT 300)
  add_test(NAME cli.derive_bounds COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/derive_bounds_test.sh $<TARGET_FILE:wpg> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.derive_bounds PROPERTIES LABELS "cli;report" TIMEOUT 300)
  # The docs name only options, scenario keys, files and links that exist (and the check itself works).
  add_test(NAME docs.references COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_references.py
                                        ${PROJECT_SOURCE_DIR} $<TARGET_FILE:wpg>)
  add_test(NAME docs.references_self_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_references.py
                                                  ${PROJECT_SOURCE_DIR} $<TARGET_FILE:wpg> --self-test)
  set_tests_properties(docs.references docs.references_self_test PROPERTIES LABELS docs TIMEOUT 60)
  add_test(NAME cli.study COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_test.sh $<TARGET_FILE:wpg> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.study PROPERTIES LABELS "cli;report" TIMEOUT 300)
  add_test(NAME cli.paper_study COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/paper_study_test.sh $<TARGET_FILE:wpg>
                                        ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.paper_study PROPERTIES LABELS "cli;report" TIMEOUT 300)
endif()


if(WPG_BUILD_TESTS AND WPG_BUILD_SIM)
  wpg_gtest(wpg_sim_tests LABEL sim SOURCES sim/simulation_test.cpp sim/sensor_model_test.cpp sim/elastic_joints_test.cpp sim/drive_model_test.cpp
          sim/disturbances_test.cpp sim/output_files_test.cpp sim/statistics_test.cpp
          LIBS wpg::sim wpg::config)
  if(WPG_BUILD_RENDER)
    wpg_gtest(wpg_render_tests LABEL render SOURCES sim/renderer_test.cpp LIBS wpg::render)
  endif()
  wpg_gtest(wpg_closed_loop_tests LABEL closed_loop SOURCES controllers/closed_loop_test.cpp
            controllers/replanning_closed_loop_test.cpp controllers/online_planner_test.cpp sim/metrics_test.cpp
            LIBS wpg::sim wpg::config)
  # 30 simulated minutes (about 4 minutes here): in `tools/test`, not in the sanitizer run (an
  # hour there); `tools/test --soak` runs it alone.
  wpg_gtest(wpg_soak_tests LABEL soak SOURCES soak/soak_test.cpp LIBS wpg::sim wpg::config)
  # It replaces malloc to count allocations, which a sanitizer's own malloc does not allow.
  if(NOT WPG_SANITIZE)
    wpg_gtest(wpg_no_allocation_tests LABEL closed_loop SOURCES controllers/no_allocation_test.cpp
              LIBS wpg::sim wpg::config)
  endif()
  # The controller on its own, on synthetic readings: no simulation linked.
  wpg_gtest(wpg_controllers_tests LABEL controllers SOURCES controllers/control_laws_test.cpp
            controllers/state_estimator_test.cpp controllers/trip_stop_test.cpp LIBS wpg::controllers)
endif()

if(WPG_BUILD_TESTS AND WPG_BUILD_PYTHON)
  # The Python API (pytest) on the build tree's package, against the CLI of the same tree.
  add_test(NAME python.api COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                   ${CMAKE_CURRENT_SOURCE_DIR}/python/test_api.py)
  set_tests_properties(python.api PROPERTIES LABELS python TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python:${CMAKE_CURRENT_SOURCE_DIR}/python;WPG_CLI=$<TARGET_FILE:wpg>;WPG_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  # wpg-view in MuJoCo's viewer on a virtual X display (Xvfb, GLX on Mesa's llvmpipe).
  add_test(NAME python.examples COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                        ${CMAKE_CURRENT_SOURCE_DIR}/python/test_examples.py)
  set_tests_properties(python.examples PROPERTIES LABELS python TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;WPG_CLI=$<TARGET_FILE:wpg>;WPG_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  add_test(NAME python.viewer COMMAND xvfb-run -a -s "-screen 0 1280x720x24" ${Python_EXECUTABLE} -m pytest -q
                                      -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/viewer)
  set_tests_properties(python.viewer PROPERTIES LABELS python TIMEOUT 600 RUN_SERIAL TRUE ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;WPG_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  # pip wheel . into a fresh virtual environment.
  add_test(NAME python.wheel COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/wheel_test.sh ${PROJECT_SOURCE_DIR}
                                     ${Python_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/python_wheel)
  set_tests_properties(python.wheel PROPERTIES LABELS "python;package" TIMEOUT 1200 RUN_SERIAL TRUE)
endif()
