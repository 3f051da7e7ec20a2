# Configures the project (no tests, no benchmarks) with MuJoCo offered each way
# cmake/WpgMuJoCo.cmake looks, and checks what it finds: the pinned version is taken, any other
# version is a configure error naming the found and the expected one, nothing at all is an error.
# Run with -DSOURCE_DIR=... -DWORK_DIR=... -DWHEEL_INCLUDE=... -DWHEEL_LIBRARY=... (the pinned
# wheel's include folder and libmujoco.so.<version>, from which the fake installations are made).
file(REMOVE_RECURSE ${WORK_DIR})
file(STRINGS ${SOURCE_DIR}/tools/python-requirements.txt pin REGEX "^mujoco==")
string(REPLACE "mujoco==" "" pinned "${pin}")
get_filename_component(library_name ${WHEEL_LIBRARY} NAME)

# configure(NAME EXPECT_OK|EXPECT_ERROR TEXT ARGS...): configure, check the result and the output.
function(configure name expectation text)
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/${name} -DWPG_BUILD_TESTS=OFF
                          -DWPG_BUILD_BENCHMARKS=OFF ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REPLACE "\n" " " all "${out} ${err}")
  string(REGEX REPLACE " +" " " all "${all}")
  string(FIND "${all}" "${text}" at)
  if(expectation STREQUAL "EXPECT_OK" AND NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: configure failed (${rc}):\n${out}\n${err}")
  elseif(expectation STREQUAL "EXPECT_ERROR" AND rc EQUAL 0)
    message(FATAL_ERROR "${name}: configure succeeded, expected an error:\n${out}")
  elseif(at EQUAL -1)
    message(FATAL_ERROR "${name}: the output does not say '${text}':\n${out}\n${err}")
  endif()
  message(STATUS "${name}: ${text}")
endfunction()

# A release tarball's layout (include/mujoco, lib/) with the given version in mujoco.h.
function(tarball dir header_version)
  file(COPY ${WHEEL_INCLUDE}/mujoco DESTINATION ${dir}/include)
  file(READ ${dir}/include/mujoco/mujoco.h header)
  string(REGEX REPLACE "#define mjVERSION_HEADER [0-9]+" "#define mjVERSION_HEADER ${header_version}" header "${header}")
  file(WRITE ${dir}/include/mujoco/mujoco.h "${header}")
  file(COPY ${WHEEL_LIBRARY} DESTINATION ${dir}/lib)
endfunction()

# An installed MuJoCo CMake package (as a source build writes one) of the given version.
function(cmake_package dir version)
  file(WRITE ${dir}/mujocoConfig.cmake "
add_library(mujoco::mujoco SHARED IMPORTED)
set_target_properties(mujoco::mujoco PROPERTIES IMPORTED_LOCATION ${WHEEL_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${WHEEL_INCLUDE})
set(mujoco_VERSION ${version})\n")
endfunction()

string(REPLACE "." ";" parts "${pinned}")
list(GET parts 0 x)
list(GET parts 1 y)
list(GET parts 2 z)
math(EXPR pinned_number "${x} * 1000000 + ${y} * 1000 + ${z}")
set(nothing -DWPG_MUJOCO_PYTHON=${WORK_DIR}/no/python)

tarball(${WORK_DIR}/tarball ${pinned_number})
configure(tarball EXPECT_OK "MuJoCo ${pinned} from MUJOCO_DIR=${WORK_DIR}/tarball" -DMUJOCO_DIR=${WORK_DIR}/tarball ${nothing})
tarball(${WORK_DIR}/tarball_3_17 3017000)
configure(tarball_other EXPECT_ERROR "MuJoCo 3.17.0 found (MUJOCO_DIR=${WORK_DIR}/tarball_3_17); wpg is built on MuJoCo ${pinned}"
          -DMUJOCO_DIR=${WORK_DIR}/tarball_3_17 ${nothing})
tarball(${WORK_DIR}/tarball_2_2_2 222)
configure(tarball_2_2_2 EXPECT_ERROR "MuJoCo 2.2.2 found" -DMUJOCO_DIR=${WORK_DIR}/tarball_2_2_2 ${nothing})
file(MAKE_DIRECTORY ${WORK_DIR}/empty)
configure(tarball_empty EXPECT_ERROR "expected include/mujoco/mujoco.h and lib/libmujoco.so.*" -DMUJOCO_DIR=${WORK_DIR}/empty ${nothing})

cmake_package(${WORK_DIR}/package ${pinned})
configure(package EXPECT_OK "MuJoCo ${pinned} from the CMake package ${WORK_DIR}/package" -Dmujoco_DIR=${WORK_DIR}/package
          -DMUJOCO_DIR=${WORK_DIR}/tarball_3_17 ${nothing})
cmake_package(${WORK_DIR}/package_2_2_2 2.2.2)
configure(package_other EXPECT_ERROR "MuJoCo 2.2.2 found (CMake package ${WORK_DIR}/package_2_2_2; -DCMAKE_DISABLE_FIND_PACKAGE_mujoco=ON skips it)"
          -Dmujoco_DIR=${WORK_DIR}/package_2_2_2 ${nothing})

configure(nothing EXPECT_ERROR "MuJoCo ${pinned} not found" ${nothing})
file(REMOVE_RECURSE ${WORK_DIR})
