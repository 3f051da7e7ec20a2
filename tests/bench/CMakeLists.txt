find_package(benchmark REQUIRED)

add_executable(wpg_planner_bench planner_bench.cpp)
target_link_libraries(wpg_planner_bench PRIVATE wpg::planner benchmark::benchmark wpg_warnings)
