# wpg::planner — the walking-pattern generator (Eigen only, no MuJoCo).
add_library(wpg_planner
  src/polynomial.cpp
  src/piecewise_polynomial.cpp
  src/spline_interpolation.cpp
  src/collocation.cpp
  src/foot_motion.cpp
  src/zmp.cpp
  src/torso_motion.cpp
  src/kinematic_limits.cpp
  src/walking_pattern.cpp
)
add_library(wpg::planner ALIAS wpg_planner)
set_target_properties(wpg_planner PROPERTIES EXPORT_NAME planner OUTPUT_NAME wpg_planner)
target_include_directories(wpg_planner PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wpg_planner PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:wpg_warnings>)
target_compile_features(wpg_planner PUBLIC cxx_std_17)

install(TARGETS wpg_planner EXPORT wpgTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/wpg DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
