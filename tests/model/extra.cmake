# independent check of the dynamics against MuJoCo and Orocos KDL: part of the suite, so a
# missing library stops the configure instead of silently dropping the check
find_package(mujoco QUIET)
if(NOT (mujoco_FOUND AND TARGET mujoco::mujoco))
  # pass on CMake's own reason: Debian's mujocoConfig.cmake reports a missing dependency (OpenGL,
  # qhull) in mujoco_NOT_FOUND_MESSAGE and only then says "not found"
  set(_ff_mujoco_reason "")
  if(mujoco_NOT_FOUND_MESSAGE)
    set(_ff_mujoco_reason " (CMake: ${mujoco_NOT_FOUND_MESSAGE})")
  endif()
  message(FATAL_ERROR "MuJoCo not found${_ff_mujoco_reason}: the tests cross-check the dynamics "
    "against it (tests/model/mujoco_check.cpp). Install the Debian packages libmujoco-dev, "
    "libqhull-dev and libgl-dev (scripts/deps.sh), or configure with -DFUZZYFORCE_BUILD_TESTS=OFF.")
endif()
add_executable(test_mujoco_check ${CMAKE_CURRENT_LIST_DIR}/mujoco_check.cpp)
target_link_libraries(test_mujoco_check PRIVATE fuzzyforce GTest::gtest_main mujoco::mujoco)
target_include_directories(test_mujoco_check PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(test_mujoco_check DISCOVERY_TIMEOUT 60)

# orocos_kdl 1.5 exports no target: a library name and include directories
find_package(orocos_kdl QUIET)
if(NOT orocos_kdl_FOUND)
  message(FATAL_ERROR "Orocos KDL not found: the tests cross-check the dynamics against it "
    "(tests/model/kdl_check.cpp). Install the Debian package liborocos-kdl-dev "
    "(scripts/deps.sh), or configure with -DFUZZYFORCE_BUILD_TESTS=OFF.")
endif()
add_executable(test_kdl_check ${CMAKE_CURRENT_LIST_DIR}/kdl_check.cpp)
target_include_directories(test_kdl_check PRIVATE ${orocos_kdl_INCLUDE_DIRS}
  ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_kdl_check PRIVATE fuzzyforce GTest::gtest_main
  ${orocos_kdl_LIBRARIES})
gtest_discover_tests(test_kdl_check DISCOVERY_TIMEOUT 60)

# the same cross-checks for any serial chain read from a URDF (SerialChain, read_urdf_chain):
# the shipped arms in robots/ and seeded random chains (tests/support/random_urdf.hpp), loaded
# by kdl_parser into KDL and by MuJoCo's own URDF importer.
#
# kdl_parser (Debian libkdl-parser-dev) ships a catkin config, kdl_parserConfig.cmake, that sets
# kdl_parser_INCLUDE_DIRS and kdl_parser_LIBRARIES (no target), but it find_package()s urdf,
# which loads pluginlib, roscpp and ament_cmake_core; the last runs a Python script that needs
# the system python3's ament_package module, and with another python3 first on PATH (pyenv) the
# whole configure stops with a FATAL_ERROR no QUIET can catch. It would also link some 30 ROS
# libraries into a test. So the header and the library are found directly: libkdl_parser.so
# carries its own dependencies (urdf, urdfdom, rosconsole, tinyxml), and its header needs only
# KDL's, urdfdom's and tinyxml's headers.
find_path(FF_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
find_library(FF_KDL_PARSER_LIBRARY kdl_parser)
find_path(FF_TINYXML_INCLUDE_DIR tinyxml.h)
find_path(FF_URDF_MODEL_INCLUDE_DIR urdf_model/model.h)
if(NOT (FF_KDL_PARSER_INCLUDE_DIR AND FF_KDL_PARSER_LIBRARY AND FF_TINYXML_INCLUDE_DIR
        AND FF_URDF_MODEL_INCLUDE_DIR))
  message(FATAL_ERROR "kdl_parser not found: the tests cross-check URDF chains against KDL "
    "(tests/model/urdf_kdl_check.cpp). Install the Debian packages libkdl-parser-dev "
    "(with libtinyxml-dev and liburdfdom-headers-dev) (scripts/deps.sh), or configure with "
    "-DFUZZYFORCE_BUILD_TESTS=OFF.")
endif()
add_executable(test_urdf_kdl_check ${CMAKE_CURRENT_LIST_DIR}/urdf_kdl_check.cpp)
target_include_directories(test_urdf_kdl_check PRIVATE ${FF_KDL_PARSER_INCLUDE_DIR}
  ${FF_TINYXML_INCLUDE_DIR} ${FF_URDF_MODEL_INCLUDE_DIR} ${orocos_kdl_INCLUDE_DIRS}
  ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_urdf_kdl_check PRIVATE fuzzyforce GTest::gtest_main
  ${FF_KDL_PARSER_LIBRARY} ${orocos_kdl_LIBRARIES})
target_compile_definitions(test_urdf_kdl_check PRIVATE FF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_urdf_kdl_check DISCOVERY_TIMEOUT 60)

# MuJoCo reads the URDF through a virtual file system (tests/support/urdf_mujoco.hpp); urdfdom
# (found by the top-level CMakeLists.txt) gives the test each link's inertial as written
add_executable(test_urdf_mujoco_check ${CMAKE_CURRENT_LIST_DIR}/urdf_mujoco_check.cpp)
target_link_libraries(test_urdf_mujoco_check PRIVATE fuzzyforce GTest::gtest_main mujoco::mujoco
  urdfdom::urdfdom_model)
target_include_directories(test_urdf_mujoco_check PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(test_urdf_mujoco_check PRIVATE FF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FF_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(test_urdf_mujoco_check DISCOVERY_TIMEOUT 60)
