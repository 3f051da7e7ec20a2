# The one MuJoCo of the project: the version pinned on the `mujoco==` line of
# tools/python-requirements.txt, as the target mujoco::mujoco. Looked for in this order:
#   1. an installed MuJoCo CMake package (a source build's lib/cmake/mujoco/mujocoConfig.cmake);
#   2. MUJOCO_DIR, a folder laid out as the release tarball (include/mujoco/mujoco.h, lib/libmujoco.so*);
#   3. the `mujoco` Python package of WPG_MUJOCO_PYTHON (default: the project's .venv/bin/python, or
#      $WPG_VENV/bin/python; filled by tools/setup): the wheel's headers and libmujoco.so.<version>.
# Whatever is found must be the pinned version: another one is a configure error naming both.
# Sets WPG_MUJOCO_VERSION ("4.2.0"), WPG_MUJOCO_VERSION_NUMBER (mjVERSION_HEADER, 4002000),
# WPG_MUJOCO_LIBRARY (the shared library's file) and WPG_MUJOCO_INCLUDE_DIR.

file(STRINGS ${PROJECT_SOURCE_DIR}/tools/python-requirements.txt wpg_mujoco_pin REGEX "^mujoco==")
if(NOT wpg_mujoco_pin MATCHES "^mujoco==([0-9]+)\\.([0-9]+)\\.([0-9]+)$")
  message(FATAL_ERROR "tools/python-requirements.txt: no line 'mujoco==X.Y.Z' (found '${wpg_mujoco_pin}')")
endif()
set(WPG_MUJOCO_VERSION "${CMAKE_MATCH_1}.${CMAKE_MATCH_2}.${CMAKE_MATCH_3}")
math(EXPR WPG_MUJOCO_VERSION_NUMBER "${CMAKE_MATCH_1} * 1000000 + ${CMAKE_MATCH_2} * 1000 + ${CMAKE_MATCH_3}")

# The version a mujoco.h declares (mjVERSION_HEADER = X * 1000000 + Y * 1000 + Z since 3.5; 222 for 2.2.2).
function(wpg_mujoco_header_version include_dir out)
  file(STRINGS ${include_dir}/mujoco/mujoco.h line REGEX "^#define mjVERSION_HEADER")
  string(REGEX MATCH "[0-9]+" number "${line}")
  set(${out} "${number}" PARENT_SCOPE)
endfunction()

function(wpg_mujoco_require found where)
  if(NOT "${found}" STREQUAL "${WPG_MUJOCO_VERSION}")
    message(FATAL_ERROR "MuJoCo ${found} found (${where}); wpg is built on MuJoCo ${WPG_MUJOCO_VERSION}, "
                        "pinned in tools/python-requirements.txt. Run tools/setup for the pinned wheel, or point "
                        "MUJOCO_DIR or WPG_MUJOCO_PYTHON at MuJoCo ${WPG_MUJOCO_VERSION}.")
  endif()
endfunction()

function(wpg_mujoco_number_to_version number out)
  math(EXPR x "${number} / 1000000")
  math(EXPR y "(${number} / 1000) % 1000")
  math(EXPR z "${number} % 1000")
  set(${out} "${x}.${y}.${z}" PARENT_SCOPE)
endfunction()

# An IMPORTED mujoco::mujoco over a header folder and a shared library.
function(wpg_mujoco_import include_dir library where)
  wpg_mujoco_header_version(${include_dir} number)
  if(number LESS 1000)  # before 3.5: one digit each, 222 for 2.2.2
    string(REGEX REPLACE "([0-9])([0-9])([0-9])" "\\1.\\2.\\3" found "${number}")
  else()
    wpg_mujoco_number_to_version(${number} found)
  endif()
  wpg_mujoco_require("${found}" "${where}")
  add_library(mujoco::mujoco SHARED IMPORTED GLOBAL)
  get_filename_component(soname ${library} NAME)
  set_target_properties(mujoco::mujoco PROPERTIES IMPORTED_LOCATION ${library} IMPORTED_SONAME ${soname}
                                                  INTERFACE_INCLUDE_DIRECTORIES ${include_dir})
endfunction()

set(MUJOCO_DIR "" CACHE PATH "A MuJoCo release folder (include/, lib/) to build against")
# The project's virtual environment: .venv, or $WPG_VENV as for tools/setup.
if(DEFINED ENV{WPG_VENV} AND NOT "$ENV{WPG_VENV}" STREQUAL "")
  set(wpg_venv "$ENV{WPG_VENV}")
else()
  set(wpg_venv "${PROJECT_SOURCE_DIR}/.venv")
endif()
if(SKBUILD AND Python_EXECUTABLE)
  set(wpg_venv_python "${Python_EXECUTABLE}")  # pip install .: the interpreter it builds for
else()
  set(wpg_venv_python "${wpg_venv}/bin/python")
endif()
set(WPG_MUJOCO_PYTHON "${wpg_venv_python}" CACHE FILEPATH
    "The Python interpreter whose mujoco package (the wheel) wpg builds against")

find_package(mujoco CONFIG QUIET)
if(mujoco_FOUND)
  # (Another MuJoCo package installed, e.g. Debian's libmujoco-dev: -DCMAKE_DISABLE_FIND_PACKAGE_mujoco=ON
  # skips it.)
  wpg_mujoco_require("${mujoco_VERSION}" "CMake package ${mujoco_DIR}; -DCMAKE_DISABLE_FIND_PACKAGE_mujoco=ON skips it")
  set(WPG_MUJOCO_SOURCE "the CMake package ${mujoco_DIR}")
elseif(MUJOCO_DIR)
  file(GLOB libraries ${MUJOCO_DIR}/lib/libmujoco.so.*)
  if(NOT EXISTS ${MUJOCO_DIR}/include/mujoco/mujoco.h OR NOT libraries)
    message(FATAL_ERROR "MUJOCO_DIR=${MUJOCO_DIR}: expected include/mujoco/mujoco.h and lib/libmujoco.so.* "
                        "(the release tarball's layout)")
  endif()
  list(GET libraries 0 library)
  wpg_mujoco_import(${MUJOCO_DIR}/include ${library} "MUJOCO_DIR=${MUJOCO_DIR}")
  set(WPG_MUJOCO_SOURCE "MUJOCO_DIR=${MUJOCO_DIR}")
elseif(EXISTS ${WPG_MUJOCO_PYTHON})
  execute_process(COMMAND ${WPG_MUJOCO_PYTHON} -c
                  "import mujoco, os; print(os.path.dirname(mujoco.HEADERS_DIR)); print(os.path.dirname(mujoco.__file__))"
                  OUTPUT_VARIABLE paths ERROR_VARIABLE error RESULT_VARIABLE status OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${WPG_MUJOCO_PYTHON} cannot import mujoco (run tools/setup): ${error}")
  endif()
  string(REPLACE "\n" ";" paths "${paths}")
  list(GET paths 0 include_dir)
  list(GET paths 1 package_dir)
  file(GLOB libraries ${package_dir}/libmujoco.so.*)
  if(NOT libraries)
    message(FATAL_ERROR "${package_dir}: the mujoco package has no libmujoco.so.*")
  endif()
  list(GET libraries 0 library)
  wpg_mujoco_import(${include_dir} ${library} "the mujoco package of ${WPG_MUJOCO_PYTHON}")
  set(WPG_MUJOCO_SOURCE "the mujoco package of ${WPG_MUJOCO_PYTHON}")
else()
  message(FATAL_ERROR "MuJoCo ${WPG_MUJOCO_VERSION} not found: no MuJoCo CMake package, no MUJOCO_DIR, and no "
                      "${WPG_MUJOCO_PYTHON} (tools/setup makes it with the pinned wheel)")
endif()

get_target_property(WPG_MUJOCO_INCLUDE_DIR mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(wpg_mujoco_imported mujoco::mujoco IMPORTED_LOCATION)
if(NOT wpg_mujoco_imported)
  get_target_property(wpg_mujoco_imported mujoco::mujoco IMPORTED_LOCATION_RELEASE)
endif()
set(WPG_MUJOCO_LIBRARY "${wpg_mujoco_imported}")
message(STATUS "MuJoCo ${WPG_MUJOCO_VERSION} from ${WPG_MUJOCO_SOURCE}: ${WPG_MUJOCO_LIBRARY}")

# The relocatable install carries its MuJoCo: the library under its SONAME beside wpg's libraries
# (the installed wpg finds it through the rpath $ORIGIN/../lib) and the headers (for consumers of
# wpg::sim, whose headers include mujoco.h); wpgConfig.cmake makes mujoco::mujoco of them.
get_filename_component(wpg_mujoco_real ${WPG_MUJOCO_LIBRARY} REALPATH)
execute_process(COMMAND objdump -p ${wpg_mujoco_real} OUTPUT_VARIABLE wpg_mujoco_dynamic)
if(NOT wpg_mujoco_dynamic MATCHES "SONAME +([^\n ]+)")
  message(FATAL_ERROR "${wpg_mujoco_real}: no SONAME")
endif()
set(WPG_MUJOCO_SONAME ${CMAKE_MATCH_1})
install(FILES ${wpg_mujoco_real} DESTINATION ${CMAKE_INSTALL_LIBDIR} RENAME ${WPG_MUJOCO_SONAME})
install(DIRECTORY ${WPG_MUJOCO_INCLUDE_DIR}/mujoco DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
