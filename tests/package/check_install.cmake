# Installs the already built project into WORK_DIR/prefix, then configures, builds and runs the
# consumer project next to this file against it. Then moves the installation out of the source
# tree and runs the installed wpg there with the source tree hidden (installed_wpg.sh). Fails on
# the first step that fails.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
# The exported package names no absolute path of the build machine: not the source or build tree,
# not the virtual environment, not a system library.
file(GLOB exported ${prefix}/lib/cmake/wpg/*.cmake)
foreach(file ${exported})
  file(READ ${file} text)
  foreach(forbidden ${SOURCE_DIR} ${BUILD_DIR} /usr/lib /usr/include /usr/local)
    string(FIND "${text}" "${forbidden}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${file} names the build machine's path ${forbidden}")
    endif()
  endforeach()
endforeach()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/package/consumer -B ${WORK_DIR}/consumer
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
run(${WORK_DIR}/consumer/wpg_consumer)
run(${WORK_DIR}/consumer/wpg_full_consumer)
message(STATUS "find_package(wpg) consumer built and ran against ${prefix}")
# The planner component of the full package needs Eigen alone: yaml-cpp is out of CMake's reach.
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/package/consumer -B ${WORK_DIR}/planner_consumer
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release -DPLANNER_ONLY=ON -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/planner_consumer)
run(${WORK_DIR}/planner_consumer/wpg_consumer)
message(STATUS "find_package(wpg COMPONENTS planner) consumer built and ran without yaml-cpp")

# The installed wpg: moved outside the source tree (the build and this work folder lie inside it)
# and run in a mount namespace with an empty tmpfs over the source tree.
string(RANDOM LENGTH 8 suffix)
set(moved /tmp/wpg-installed-${suffix})
file(REMOVE_RECURSE ${moved})
file(RENAME ${prefix} ${moved})
file(COPY ${SOURCE_DIR}/tests/package/installed_wpg.sh ${SOURCE_DIR}/tests/cli/common.sh DESTINATION ${moved})
# A Python for the figures outside the source tree and its .venv: the pinned packages marked 'plots'
# (no MuJoCo: the installed wpg must carry its own), from pip's cache when tools/setup filled it.
file(STRINGS ${SOURCE_DIR}/tools/python-requirements.txt plots REGEX "# plots$")
list(TRANSFORM plots REPLACE " *# plots$" "")
run(/usr/bin/python3 -m venv ${moved}/python)
run(${moved}/python/bin/python -m pip install -q --disable-pip-version-check --no-deps ${plots})
execute_process(COMMAND ${CMAKE_COMMAND} -E env WPG_PYTHON=${moved}/python/bin/python
                        unshare --mount sh -c "mount -t tmpfs none \"$1\" && bash \"$2\" \"$3\" \"$1\""
                        hide ${SOURCE_DIR} ${moved}/installed_wpg.sh ${moved}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(REMOVE_RECURSE ${moved})
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed wpg failed without the source tree (${rc}):\n${out}\n${err}")
endif()
message(STATUS "${out}")
