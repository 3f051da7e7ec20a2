# The Python package wpg (python/wpg) and its C++ core, the extension wpg._wpg (pybind11). Built by
# `pip install .` (scikit-build-core, pyproject.toml) or with -DWPG_BUILD_PYTHON=ON in a build
# tree (tools/test: build/python/wpg, for pytest). The extension uses the MuJoCo library of the
# pinned `mujoco` package beside it (rpath $ORIGIN/../mujoco), the one `import mujoco` loads.
# The project's interpreter deliberately (.venv, the one with the pinned mujoco), not the first
# python3 on PATH; pip install . gives its own.
if(NOT SKBUILD)
  set(Python_EXECUTABLE ${WPG_MUJOCO_PYTHON} CACHE FILEPATH "The Python the package is built for" FORCE)
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
execute_process(COMMAND ${Python_EXECUTABLE} -m pybind11 --cmakedir OUTPUT_VARIABLE pybind11_cmake_dir
                RESULT_VARIABLE status OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${Python_EXECUTABLE} has no pybind11 (tools/setup installs the pinned one)")
endif()
set(pybind11_DIR ${pybind11_cmake_dir} CACHE PATH "pybind11 of the package's Python" FORCE)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(wpg_python MODULE src/module.cpp)
set_target_properties(wpg_python PROPERTIES OUTPUT_NAME _wpg LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/wpg
                                            INSTALL_RPATH "$ORIGIN/../mujoco")
target_compile_definitions(wpg_python PRIVATE WPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(wpg_python PRIVATE wpg::sim wpg::config wpg::controllers wpg::planner wpg_warnings)

# The package's Python files next to the extension in the build tree, so that build/python is
# importable as it is (PYTHONPATH=build/python).
file(GLOB wpg_python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/wpg/*)
foreach(file ${wpg_python_files})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${CMAKE_CURRENT_BINARY_DIR}/wpg/${name} COPYONLY)
endforeach()

# The wheel (scikit-build-core installs the component python only): the extension, the package,
# and the data it runs with (wpg/data: models, scenarios, sweeps).
install(TARGETS wpg_python LIBRARY DESTINATION wpg COMPONENT python EXCLUDE_FROM_ALL)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/wpg/ DESTINATION wpg COMPONENT python EXCLUDE_FROM_ALL)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_SOURCE_DIR}/sweeps
        DESTINATION wpg/data COMPONENT python EXCLUDE_FROM_ALL)
