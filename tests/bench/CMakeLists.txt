# The benchmarks of the components built: the planner's always, the closed loop's and the
# renderer's with the simulator and the renderer (one program, so that one filter picks any).
find_package(benchmark REQUIRED)

add_executable(wpg_planner_bench planner_bench.cpp)
target_link_libraries(wpg_planner_bench PRIVATE wpg::planner benchmark::benchmark wpg_warnings)
if(WPG_BUILD_SIM AND WPG_BUILD_RENDER)
  target_sources(wpg_planner_bench PRIVATE walking_pattern_bench.cpp sim_bench.cpp)
  target_link_libraries(wpg_planner_bench PRIVATE wpg::config wpg::sim wpg::controllers wpg::render)
endif()
target_compile_definitions(wpg_planner_bench PRIVATE WPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
