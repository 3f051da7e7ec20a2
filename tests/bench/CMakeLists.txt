find_package(benchmark REQUIRED)

add_executable(wpg_planner_bench planner_bench.cpp walking_pattern_bench.cpp sim_bench.cpp)
target_link_libraries(wpg_planner_bench PRIVATE wpg::planner wpg::config wpg::sim wpg::controllers wpg::render benchmark::benchmark wpg_warnings)
target_compile_definitions(wpg_planner_bench PRIVATE WPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
