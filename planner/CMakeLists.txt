# wpg::planner — the walking-pattern generator (Eigen only, no MuJoCo).
wpg_component(planner
  SOURCES
    src/polynomial.cpp
    src/piecewise_polynomial.cpp
    src/spline_interpolation.cpp
    src/collocation.cpp
    src/foot_motion.cpp
    src/zmp.cpp
    src/torso_motion.cpp
    src/torso_orientation.cpp
    src/kinematic_limits.cpp
    src/methods.cpp
    src/walking_pattern.cpp
    src/replanning.cpp
    src/online_input.cpp
  PUBLIC wpg::base Eigen3::Eigen)
