# Python module `flexhex` (pybind11, Debian's pybind11-dev): built into build/python, so that
# PYTHONPATH=build/python imports it; installed into the interpreter's site directory.
#
# The interpreter is chosen before pybind11 looks for one: FLEXHEX_PYTHON_EXECUTABLE if set,
# else the first of python3 on PATH and /usr/bin/python3 that imports numpy (a pyenv python
# first on PATH often lacks Debian's python3-numpy; the module needs it at run time).
set(FLEXHEX_PYTHON_EXECUTABLE "" CACHE FILEPATH "Python interpreter the module is built for")
if(NOT FLEXHEX_PYTHON_EXECUTABLE)
  find_program(FLEXHEX_PYTHON_ON_PATH NAMES python3)
  foreach(py ${FLEXHEX_PYTHON_ON_PATH} /usr/bin/python3)
    if(NOT FLEXHEX_PYTHON_EXECUTABLE AND EXISTS ${py})
      execute_process(COMMAND ${py} -c "import numpy" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
      if(rc EQUAL 0)
        set(FLEXHEX_PYTHON_EXECUTABLE ${py} CACHE FILEPATH
            "Python interpreter the module is built for" FORCE)
      endif()
    endif()
  endforeach()
endif()
if(NOT FLEXHEX_PYTHON_EXECUTABLE)
  message(WARNING "FLEXHEX_BUILD_PYTHON: no python3 with numpy found (apt install python3-numpy);"
                  " building for the first python3 pybind11 finds")
else()
  set(Python_EXECUTABLE ${FLEXHEX_PYTHON_EXECUTABLE})
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

# NO_EXTRAS: no LTO or strip — the module is a thin wrapper, and LTO only slows its link.
pybind11_add_module(flexhex_python NO_EXTRAS ${CMAKE_CURRENT_SOURCE_DIR}/flexhex_module.cpp)
set_target_properties(flexhex_python PROPERTIES OUTPUT_NAME flexhex
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(flexhex_python PRIVATE flexhex::flexhex flexhex_warnings)
target_compile_definitions(flexhex_python PRIVATE FLEXHEX_VERSION="${PROJECT_VERSION}")

# Install: the interpreter's site directory (Python_SITEARCH, e.g. /usr/lib/python3/dist-packages)
# taken relative to its prefix (sys.prefix, /usr), below CMAKE_INSTALL_PREFIX — so
# `cmake --install build --prefix /usr` puts it exactly into Python_SITEARCH, and any other
# prefix gets the same layout below it (then add that folder to PYTHONPATH).
execute_process(COMMAND ${Python_EXECUTABLE} -c "import sys; print(sys.prefix)"
                OUTPUT_VARIABLE FLEXHEX_PYTHON_PREFIX OUTPUT_STRIP_TRAILING_WHITESPACE)
cmake_path(IS_PREFIX FLEXHEX_PYTHON_PREFIX "${Python_SITEARCH}" NORMALIZE FLEXHEX_SITE_UNDER_PREFIX)
if(FLEXHEX_SITE_UNDER_PREFIX)
  file(RELATIVE_PATH FLEXHEX_PYTHON_SITE_DEFAULT ${FLEXHEX_PYTHON_PREFIX} ${Python_SITEARCH})
else()
  set(FLEXHEX_PYTHON_SITE_DEFAULT ${Python_SITEARCH})
endif()
set(FLEXHEX_PYTHON_INSTALL_DIR ${FLEXHEX_PYTHON_SITE_DEFAULT} CACHE STRING
    "Where `cmake --install` puts the Python module (relative: below CMAKE_INSTALL_PREFIX)")
install(TARGETS flexhex_python LIBRARY DESTINATION ${FLEXHEX_PYTHON_INSTALL_DIR} COMPONENT python)
message(STATUS "flexhex Python module for ${Python_EXECUTABLE} (${Python_VERSION}); installs into "
               "${FLEXHEX_PYTHON_INSTALL_DIR}")
