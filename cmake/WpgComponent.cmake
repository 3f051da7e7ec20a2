# wpg_component(<name> SOURCES ... [PUBLIC ...] [PRIVATE ...])
# A library wpg_<name> with the alias wpg::<name>, public headers in <name>/include, installed and
# exported with the package as its component <name> (export set wpg_<name>Targets).
function(wpg_component name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(wpg_${name} ${ARG_SOURCES})
  add_library(wpg::${name} ALIAS wpg_${name})
  set_target_properties(wpg_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME wpg_${name})
  target_include_directories(wpg_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(wpg_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} $<BUILD_INTERFACE:wpg_warnings>)
  target_compile_features(wpg_${name} PUBLIC cxx_std_17)
  install(TARGETS wpg_${name} EXPORT wpg_${name}Targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/wpg DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
