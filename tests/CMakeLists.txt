find_package(GTest REQUIRED)
include(GoogleTest)

# The optimisation level of the test executables' own sources (everything compiled in tests/,
# the <area>/extra.cmake checks included), after the build type's flags, so it wins; the library
# (src/) keeps the build type's flags, whatever this says. Empty (the default): the build type's
# level for the tests too. scripts/test.sh (the Release suite) and scripts/sanitize.sh pass -O1:
# the test sources compile in about a quarter (Release) to a third (sanitizers) less CPU time,
# and the suite runs as fast, because its time is spent in the library, which keeps its flags
# (docs/ci.md).
set(FUZZYFORCE_TEST_OPT "" CACHE STRING
  "Optimisation flag for the sources under tests/ only (e.g. -O1); empty: the build type's")
if(FUZZYFORCE_TEST_OPT)
  if(NOT FUZZYFORCE_TEST_OPT MATCHES "^-O[0-3gs]?$")
    message(FATAL_ERROR "FUZZYFORCE_TEST_OPT=${FUZZYFORCE_TEST_OPT}: expected one -O flag")
  endif()
  add_compile_options(${FUZZYFORCE_TEST_OPT})
endif()

# one test executable per area keeps rebuilds small; every *_test.cpp under tests/<area>/ is picked up
file(GLOB FF_TEST_AREAS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${FF_TEST_AREAS})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${area} AND NOT area STREQUAL "golden" AND NOT area STREQUAL "data" AND NOT area STREQUAL "support")
    file(GLOB area_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*_test.cpp)
    if(area_sources)
      add_executable(test_${area} ${area_sources})
      target_link_libraries(test_${area} PRIVATE fuzzyforce GTest::gtest_main fmt::fmt yaml-cpp)
      target_include_directories(test_${area} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      target_compile_definitions(test_${area} PRIVATE
        FF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FF_BINARY_DIR="${PROJECT_BINARY_DIR}")
      gtest_discover_tests(test_${area} DISCOVERY_TIMEOUT 60)
    endif()
    # optional test targets with extra dependencies (fuzzylite, MuJoCo, KDL) live in <area>/extra.cmake
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/extra.cmake)
      include(${CMAKE_CURRENT_SOURCE_DIR}/${area}/extra.cmake)
    endif()
  endif()
endforeach()
