# The wpg command line: one file per command, shared pieces in cli.h, the CSV files in csv_files.h.
add_executable(wpg main.cpp check.cpp options.cpp environment.cpp csv_files.cpp plan.cpp sim.cpp snapshot.cpp compare.cpp
                   report.cpp sweep.cpp)
# CLI11 (Debian libcli11-dev), headers only: the options and the help text.
find_path(WPG_CLI11_INCLUDE CLI/CLI.hpp REQUIRED)
target_include_directories(wpg PRIVATE ${WPG_CLI11_INCLUDE})
target_link_libraries(wpg PRIVATE wpg::config wpg::planner wpg::controllers wpg::render wpg_warnings)
# Where wpg finds its data (dataDirectory in cli.h): the source tree when it runs from this build
# folder, else share/wpg relative to its bin folder.
set(WPG_DATA_DESTINATION ${CMAKE_INSTALL_DATADIR}/wpg)
file(RELATIVE_PATH data_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${WPG_DATA_DESTINATION})
target_compile_definitions(wpg PRIVATE WPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WPG_VERSION="${PROJECT_VERSION}"
                                       WPG_BUILD_DIR="${CMAKE_CURRENT_BINARY_DIR}" WPG_DATA_FROM_BIN="${data_from_bin}"
                                       WPG_VENV_PYTHON="${WPG_MUJOCO_PYTHON}")
# The installed wpg loads the MuJoCo installed beside it (cmake/WpgMuJoCo.cmake), wherever the
# prefix is moved.
file(RELATIVE_PATH lib_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(wpg PROPERTIES INSTALL_RPATH "$ORIGIN/${lib_from_bin}")
install(TARGETS wpg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_SOURCE_DIR}/sweeps
        DESTINATION ${WPG_DATA_DESTINATION})
install(FILES ${PROJECT_SOURCE_DIR}/tools/report/make_report.py DESTINATION ${WPG_DATA_DESTINATION}/tools/report)
install(FILES ${PROJECT_SOURCE_DIR}/tools/sweep/plots.py DESTINATION ${WPG_DATA_DESTINATION}/tools/sweep)
