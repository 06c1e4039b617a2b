# The pytest suite of the Python module (tests/python/test_*.py), one ctest per file so that
# `ctest -j` spreads them, and the Python examples (examples/python/*.py) run headless into a
# temporary folder. Registered only when the module is built and its interpreter has pytest,
# numpy and matplotlib (Debian: python3-pytest, python3-numpy, python3-matplotlib).
if(FUZZYFORCE_PYTHON)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy, matplotlib"
                  RESULT_VARIABLE ff_py_test_rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT ff_py_test_rc EQUAL 0)
    message(STATUS "fuzzyforce: ${Python3_EXECUTABLE} lacks pytest, numpy or matplotlib; "
                   "the Python tests are not registered (scripts/deps.sh installs them)")
  else()
    set(ff_py_env
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
      "FUZZYFORCE_CLI=$<TARGET_FILE:fuzzyforce_app>"
      "FUZZYFORCE_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
      "MPLBACKEND=Agg"
      "PYTHONDONTWRITEBYTECODE=1")
    file(GLOB ff_py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/test_*.py)
    foreach(t ${ff_py_tests})
      get_filename_component(name ${t} NAME_WE)
      add_test(NAME python.${name}
               COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
               WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
      set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${ff_py_env}" LABELS python)
    endforeach()
    file(GLOB ff_py_examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/python/*.py)
    foreach(e ${ff_py_examples})
      get_filename_component(name ${e} NAME_WE)
      add_test(NAME python.example.${name}
               COMMAND ${Python3_EXECUTABLE} ${e} --out ${PROJECT_BINARY_DIR}/examples-out/${name}
               WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
      set_tests_properties(python.example.${name} PROPERTIES ENVIRONMENT "${ff_py_env}"
                           LABELS python)
    endforeach()
  endif()
endif()
