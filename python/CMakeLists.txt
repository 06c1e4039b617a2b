# The Python extension module `fuzzyforce` (pybind11): a thin layer over the C++ library
# (docs/python.md). Built when FUZZYFORCE_PYTHON is on; installed by
# `cmake --install BUILD --component python` into the interpreter's site-packages under
# CMAKE_INSTALL_PREFIX (Debian: /usr/local/lib/python3.X/dist-packages, on python3's path).

# NO_EXTRAS: no LTO (a slow link, and GCC 12 false -Wstringop-overflow warnings under it)
# one module file and its parts (python/bindings.hpp): each bind_X.cpp exposes one area
pybind11_add_module(fuzzyforce_python MODULE NO_EXTRAS
  fuzzyforce_module.cpp convert.cpp python_controller.cpp
  bind_scenario.cpp bind_run.cpp bind_simulator.cpp bind_robot.cpp bind_fuzzy.cpp bind_sweep.cpp)
set_target_properties(fuzzyforce_python PROPERTIES OUTPUT_NAME fuzzyforce
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(fuzzyforce_python PRIVATE fuzzyforce fmt::fmt)
target_compile_options(fuzzyforce_python PRIVATE -Wall -Wextra)

# where the interpreter installs platform modules, relative to its prefix (Debian's posix_local
# scheme puts them under /usr/local, a virtual environment or pyenv under sys.prefix)
if(NOT FUZZYFORCE_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c
      "import os, sys, sysconfig; s = sysconfig.get_default_scheme(); b = '/usr/local' if s == 'posix_local' else sys.prefix; print(os.path.relpath(sysconfig.get_path('platlib'), b))"
    OUTPUT_VARIABLE _ff_py_rel OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _ff_py_rc)
  if(NOT _ff_py_rc EQUAL 0 OR _ff_py_rel STREQUAL "")
    set(_ff_py_rel "lib/python3/dist-packages")
  endif()
  set(FUZZYFORCE_PYTHON_INSTALL_DIR "${_ff_py_rel}" CACHE STRING
      "where `cmake --install` puts the Python module, relative to CMAKE_INSTALL_PREFIX")
endif()
install(TARGETS fuzzyforce_python
  LIBRARY DESTINATION ${FUZZYFORCE_PYTHON_INSTALL_DIR} COMPONENT python)
message(STATUS "fuzzyforce: Python module for ${Python3_EXECUTABLE}, installed into "
               "${CMAKE_INSTALL_PREFIX}/${FUZZYFORCE_PYTHON_INSTALL_DIR}")
