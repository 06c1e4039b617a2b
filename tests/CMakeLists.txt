find_package(GTest REQUIRED)
include(GoogleTest)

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
