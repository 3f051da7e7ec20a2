# wpg::sim — the simulated robot: the MuJoCo world of a scenario, its sensors through the sensor
# model, the closed loop that hosts the controller (controllers/ does not depend on this), the
# metrics of a run.
wpg_component(sim SOURCES src/simulation.cpp src/sensor_model.cpp src/closed_loop.cpp src/metrics.cpp
              src/disturbances.cpp src/output_files.cpp src/run_log.cpp src/statistics.cpp
              PUBLIC wpg::planner wpg::controllers mujoco::mujoco)

# The parameter structs of the simulated side alone (no MuJoCo), for config/.
add_library(wpg_sim_parameters INTERFACE)
add_library(wpg::sim_parameters ALIAS wpg_sim_parameters)
set_target_properties(wpg_sim_parameters PROPERTIES EXPORT_NAME sim_parameters)
target_include_directories(wpg_sim_parameters INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wpg_sim_parameters INTERFACE wpg::controller_parameters)
install(TARGETS wpg_sim_parameters EXPORT wpg_configTargets)

if(WPG_BUILD_RENDER)
  # wpg::render — headless off-screen rendering (EGL or OSMesa) of a simulation, PNG frames and videos.
  # Separate from wpg::sim so that a simulation without rendering never touches GL. The GL backends
  # are loaded at run time (gl_context.h): only their headers are needed here, and neither library
  # is linked, so the exported package names no library of this machine. stb_image_write is
  # compiled in from its header (png_writer.cpp).
  find_path(WPG_OSMESA_INCLUDE GL/osmesa.h REQUIRED)
  find_path(WPG_EGL_INCLUDE EGL/egl.h REQUIRED)
  find_path(WPG_STB_INCLUDE stb/stb_image_write.h REQUIRED)
  wpg_component(render SOURCES src/renderer.cpp src/gl_context.cpp src/png_writer.cpp src/video.cpp
                PUBLIC wpg::sim PRIVATE ${CMAKE_DL_LIBS})
  target_include_directories(wpg_render PRIVATE ${WPG_OSMESA_INCLUDE} ${WPG_EGL_INCLUDE} ${WPG_STB_INCLUDE})
endif()
