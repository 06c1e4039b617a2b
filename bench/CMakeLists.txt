# Google Benchmark suite (top level: -DFUZZYFORCE_BUILD_BENCH=ON; bench/run.sh runs it and
# writes docs/performance.md). The peers are optional: each is compiled in only when found, so
# ours and a peer always run in the same process, on the same inputs.
find_package(benchmark REQUIRED)

set(FF_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ours_bench.cpp)
set(FF_BENCH_LIBS fuzzyforce benchmark::benchmark_main)

find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  list(APPEND FF_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/kdl_bench.cpp)
  list(APPEND FF_BENCH_LIBS ${orocos_kdl_LIBRARIES})
  set(FF_BENCH_INCLUDES ${orocos_kdl_INCLUDE_DIRS})
  # the 6- and 7-joint rows read the URDF with kdl_parser, found by header and library as in
  # tests/model/extra.cmake (its catkin config pulls in ROS's CMake)
  find_path(FF_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
  find_library(FF_KDL_PARSER_LIBRARY kdl_parser)
  find_path(FF_TINYXML_INCLUDE_DIR tinyxml.h)
  find_path(FF_URDF_MODEL_INCLUDE_DIR urdf_model/model.h)
  if(FF_KDL_PARSER_INCLUDE_DIR AND FF_KDL_PARSER_LIBRARY AND FF_TINYXML_INCLUDE_DIR
     AND FF_URDF_MODEL_INCLUDE_DIR)
    list(APPEND FF_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/urdf_kdl_bench.cpp)
    list(APPEND FF_BENCH_LIBS ${FF_KDL_PARSER_LIBRARY})
    list(APPEND FF_BENCH_INCLUDES ${FF_KDL_PARSER_INCLUDE_DIR} ${FF_TINYXML_INCLUDE_DIR}
      ${FF_URDF_MODEL_INCLUDE_DIR})
  else()
    message(STATUS "bench: kdl_parser not found, the 6- and 7-joint KDL rows are left out")
  endif()
else()
  message(STATUS "bench: orocos_kdl not found, the KDL rows are left out")
endif()

find_package(mujoco QUIET)
if(mujoco_FOUND AND TARGET mujoco::mujoco)
  list(APPEND FF_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mujoco_bench.cpp)
  list(APPEND FF_BENCH_LIBS mujoco::mujoco)
else()
  message(STATUS "bench: mujoco not found, the MuJoCo rows are left out")
endif()

find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(FF_BENCH_FUZZYLITE QUIET IMPORTED_TARGET fuzzylite)
endif()
if(FF_BENCH_FUZZYLITE_FOUND)
  list(APPEND FF_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzzylite_bench.cpp)
  list(APPEND FF_BENCH_LIBS PkgConfig::FF_BENCH_FUZZYLITE)
else()
  message(STATUS "bench: fuzzylite not found, the fuzzylite rows are left out")
endif()

add_executable(ff_bench ${FF_BENCH_SOURCES})
target_link_libraries(ff_bench PRIVATE ${FF_BENCH_LIBS})
# the MJCF arm, the KDL chain and the URDF peers are shared with the cross-check tests
# (tests/support/)
target_include_directories(ff_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests
  ${FF_BENCH_INCLUDES})
target_compile_definitions(ff_bench PRIVATE FF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(ff_bench PRIVATE -Wall -Wextra)

add_executable(ff_jitter ${CMAKE_CURRENT_SOURCE_DIR}/jitter.cpp)
target_link_libraries(ff_jitter PRIVATE fuzzyforce)
target_include_directories(ff_jitter PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(ff_jitter PRIVATE FF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(ff_jitter PRIVATE -Wall -Wextra)
