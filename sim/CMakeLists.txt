# wpg::sim — the MuJoCo simulation of the robot in a scenario's world.
find_package(mujoco REQUIRED)
wpg_component(sim SOURCES src/simulation.cpp PUBLIC wpg::planner mujoco::mujoco)

# wpg::render — headless off-screen rendering (OSMesa) of a simulation, PNG frames and videos.
# Separate from wpg::sim so that a simulation without rendering never touches GL.
find_library(WPG_OSMESA_LIBRARY OSMesa REQUIRED)
find_path(WPG_OSMESA_INCLUDE GL/osmesa.h REQUIRED)
find_library(WPG_STB_LIBRARY stb REQUIRED)
find_path(WPG_STB_INCLUDE stb/stb_image_write.h REQUIRED)
wpg_component(render SOURCES src/renderer.cpp src/video.cpp PUBLIC wpg::sim PRIVATE ${WPG_OSMESA_LIBRARY} ${WPG_STB_LIBRARY})
target_include_directories(wpg_render PRIVATE ${WPG_OSMESA_INCLUDE} ${WPG_STB_INCLUDE})
