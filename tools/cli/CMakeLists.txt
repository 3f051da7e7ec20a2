# The wpg command line: one file per command, shared pieces in cli.h.
add_executable(wpg main.cpp arguments.cpp outputs.cpp plan.cpp simulate.cpp report.cpp sweep.cpp)
target_link_libraries(wpg PRIVATE wpg::config wpg::planner wpg::controllers wpg::render wpg_warnings)
target_compile_definitions(wpg PRIVATE WPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WPG_VERSION="${PROJECT_VERSION}")
install(TARGETS wpg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
