# wpg::base — what every layer may use: the project's error types (wpg/error.h). Headers only, the
# C++ standard library only.
add_library(wpg_base INTERFACE)
add_library(wpg::base ALIAS wpg_base)
set_target_properties(wpg_base PROPERTIES EXPORT_NAME base)
target_include_directories(wpg_base INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(wpg_base INTERFACE cxx_std_17)
install(TARGETS wpg_base EXPORT wpg_plannerTargets)
install(DIRECTORY include/wpg DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
