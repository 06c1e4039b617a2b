# independent check of the dynamics against MuJoCo and Orocos KDL (each built only when found)
find_package(mujoco QUIET)
if(mujoco_FOUND AND TARGET mujoco::mujoco)
  add_executable(test_mujoco_check ${CMAKE_CURRENT_LIST_DIR}/mujoco_check.cpp)
  target_link_libraries(test_mujoco_check PRIVATE fuzzyforce GTest::gtest_main mujoco::mujoco)
  target_include_directories(test_mujoco_check PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(test_mujoco_check DISCOVERY_TIMEOUT 60)
else()
  message(STATUS "mujoco not found: test_mujoco_check is not built")
endif()

# orocos_kdl 1.5 exports no target: a library name and include directories
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  add_executable(test_kdl_check ${CMAKE_CURRENT_LIST_DIR}/kdl_check.cpp)
  target_include_directories(test_kdl_check PRIVATE ${orocos_kdl_INCLUDE_DIRS}
    ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(test_kdl_check PRIVATE fuzzyforce GTest::gtest_main
    ${orocos_kdl_LIBRARIES})
  gtest_discover_tests(test_kdl_check DISCOVERY_TIMEOUT 60)
else()
  message(STATUS "orocos_kdl not found: test_kdl_check is not built")
endif()
