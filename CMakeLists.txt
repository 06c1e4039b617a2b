cmake_minimum_required(VERSION 3.25)
project(fuzzyforce VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FUZZYFORCE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FUZZYFORCE_BUILD_BENCH "Build the Google Benchmark suite" OFF)
option(FUZZYFORCE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FUZZYFORCE_BUILD_FUZZ "Build the libFuzzer targets (clang only)" OFF)

if(FUZZYFORCE_BUILD_FUZZ)
  # coverage instrumentation for everything fuzzyforce compiles; the fuzz targets add the driver
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FUZZYFORCE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(TBB REQUIRED)
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)
# the MuJoCo plant (plant.engine: mujoco, docs/plants.md): Debian's libmujoco-dev 2.2.2 (with
# libqhull-dev and libgl-dev, scripts/deps.sh); tinyxml2 (urdfdom's parser) edits its XML
find_package(mujoco REQUIRED)
find_package(tinyxml2 REQUIRED)

# Python bindings (python/, docs/python.md): on by default when Python 3 with its headers and
# pybind11 are found. Debian's /usr/bin/python3 is preferred: numpy, pytest and matplotlib come
# from apt for it (an interpreter earlier on PATH, such as pyenv's, lacks them); pass
# -DPython3_EXECUTABLE=... for another. Off under the sanitizers (an extension module of an
# ASan build needs the runtime preloaded into python3) and in the fuzz build (clang, libFuzzer).
set(FF_PYTHON_DEFAULT OFF)
if(NOT FUZZYFORCE_SANITIZE AND NOT FUZZYFORCE_BUILD_FUZZ)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.8 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(FF_PYTHON_DEFAULT ON)
  endif()
endif()
option(FUZZYFORCE_PYTHON "Build the Python module fuzzyforce (pybind11)" ${FF_PYTHON_DEFAULT})
if(FUZZYFORCE_PYTHON AND (FUZZYFORCE_SANITIZE OR FUZZYFORCE_BUILD_FUZZ))
  message(STATUS "fuzzyforce: FUZZYFORCE_PYTHON is off under the sanitizers and the fuzz build")
  set(FUZZYFORCE_PYTHON OFF)
endif()
if(FUZZYFORCE_PYTHON)
  find_package(Python3 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG REQUIRED)
endif()

include(GNUInstallDirs)

# The library is a stack of layers (docs/architecture.md), each a target that links only the
# layers below it. A layer compiles against a staged include tree that holds its own headers
# and (through its dependencies) theirs, nothing above: an include of a higher layer fails to
# build. `fuzzyforce` (fuzzyforce::fuzzyforce) gathers every layer.
include(cmake/layers.cmake)
ff_layer(ff_core      AREA core)
ff_layer(ff_schema    AREA schema     DEPS ff_core PRIVATE_DEPS yaml-cpp fmt::fmt)
ff_layer(ff_fuzzy     AREA fuzzy      DEPS ff_core PRIVATE_DEPS fmt::fmt)
ff_layer(ff_model     AREA model      DEPS ff_core
         PRIVATE_DEPS urdfdom::urdfdom_model console_bridge::console_bridge)
ff_layer(ff_geometry  AREA geometry   DEPS ff_core ff_schema PRIVATE_DEPS fmt::fmt)
ff_layer(ff_contact   AREA contact    DEPS ff_core ff_schema PRIVATE_DEPS fmt::fmt)
ff_layer(ff_trajectory AREA trajectory DEPS ff_geometry PRIVATE_DEPS fmt::fmt)
ff_layer(ff_control   AREA control    DEPS ff_model ff_fuzzy ff_schema PRIVATE_DEPS fmt::fmt)
ff_layer(ff_io        AREA io         DEPS ff_core PRIVATE_DEPS fmt::fmt)
ff_layer(ff_sim       AREA sim
         DEPS ff_control ff_contact ff_geometry ff_trajectory ff_io
         PRIVATE_DEPS fmt::fmt mujoco::mujoco tinyxml2::tinyxml2)
ff_layer(ff_scenario  AREA scenario   DEPS ff_sim PRIVATE_DEPS fmt::fmt)
ff_layer(ff_view      AREA view       DEPS ff_scenario
         PRIVATE_DEPS fmt::fmt urdfdom::urdfdom_model console_bridge::console_bridge)
ff_layer(ff_report    AREA report     DEPS ff_scenario ff_view PRIVATE_DEPS fmt::fmt TBB::tbb)
ff_layer(ff_sweep     AREA sweep      DEPS ff_scenario ff_view PRIVATE_DEPS fmt::fmt TBB::tbb)
ff_layer(ff_arena     AREA arena      DEPS ff_sweep PRIVATE_DEPS fmt::fmt)

# The JavaScript of the HTML pages (docs/viewer.md): viewer/bundle.sh runs `npm ci` on the pinned
# viewer/package-lock.json and esbuild into one script at build time; ff_view inlines it into every
# page it writes (it looks for $FUZZYFORCE_VIEWER_BUNDLE, this build's bundle, the installed one).
option(FUZZYFORCE_BUILD_VIEWER "Bundle the HTML viewer's JavaScript (needs node and npm)" ON)
find_program(FF_NODE node)
find_program(FF_NPM npm)
set(FF_VIEWER_BUNDLE ${CMAKE_BINARY_DIR}/viewer/fuzzyforce-viewer.js)
set(FF_VIEWER_INSTALLED ${CMAKE_INSTALL_FULL_DATADIR}/fuzzyforce/fuzzyforce-viewer.js)
target_compile_definitions(ff_view PRIVATE FUZZYFORCE_VIEWER_BUNDLE="${FF_VIEWER_BUNDLE}"
  FUZZYFORCE_VIEWER_INSTALLED="${FF_VIEWER_INSTALLED}")
if(FUZZYFORCE_BUILD_VIEWER AND FF_NODE AND FF_NPM)
  file(GLOB FF_VIEWER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/viewer/src/*.js)
  add_custom_command(OUTPUT ${FF_VIEWER_BUNDLE}
    COMMAND ${PROJECT_SOURCE_DIR}/viewer/bundle.sh ${CMAKE_BINARY_DIR}/viewer/npm ${FF_VIEWER_BUNDLE}
    DEPENDS ${FF_VIEWER_SOURCES} ${PROJECT_SOURCE_DIR}/viewer/build.mjs
      ${PROJECT_SOURCE_DIR}/viewer/package.json ${PROJECT_SOURCE_DIR}/viewer/package-lock.json
      ${PROJECT_SOURCE_DIR}/viewer/bundle.sh
    COMMENT "viewer: npm ci + esbuild" VERBATIM)
  add_custom_target(ff_viewer_bundle ALL DEPENDS ${FF_VIEWER_BUNDLE})
  install(FILES ${FF_VIEWER_BUNDLE} DESTINATION ${CMAKE_INSTALL_DATADIR}/fuzzyforce)
else()
  message(STATUS "viewer: node/npm not found or FUZZYFORCE_BUILD_VIEWER=OFF: no bundle, "
                 "`fuzzyforce view` will say so")
endif()

add_library(fuzzyforce INTERFACE)
add_library(fuzzyforce::fuzzyforce ALIAS fuzzyforce)
target_link_libraries(fuzzyforce INTERFACE ${FF_LAYERS})
target_include_directories(fuzzyforce INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(fuzzyforce PROPERTIES EXPORT_NAME fuzzyforce)

file(GLOB FUZZYFORCE_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/fuzzyforce/*.cpp)
add_executable(fuzzyforce_app ${FUZZYFORCE_APP_SOURCES})
set_target_properties(fuzzyforce_app PROPERTIES OUTPUT_NAME fuzzyforce)
target_link_libraries(fuzzyforce_app PRIVATE fuzzyforce CLI11::CLI11 fmt::fmt)
if(TARGET ff_viewer_bundle)
  add_dependencies(fuzzyforce_app ff_viewer_bundle)
endif()
target_compile_options(fuzzyforce_app PRIVATE -Wall -Wextra)
target_compile_definitions(fuzzyforce_app PRIVATE
  FUZZYFORCE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

# install + exported package config so find_package(fuzzyforce) works
install(TARGETS ${FF_LAYERS} fuzzyforce EXPORT fuzzyforceTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS fuzzyforce_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# the public headers only: not the layers' private ones (detail/, sweep/detail.hpp) nor the
# paper study's grid (report/study.hpp); tests/install checks it
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  PATTERN "detail" EXCLUDE
  PATTERN "detail.hpp" EXCLUDE
  REGEX "report/study\\.hpp$" EXCLUDE)
install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fuzzyforce/scenarios)
# the arena's released tuned gains, found by `fuzzyforce arena` from any folder (shipped.hpp)
install(DIRECTORY docs/arena/tuned/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fuzzyforce/arena/tuned)
install(EXPORT fuzzyforceTargets NAMESPACE fuzzyforce::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fuzzyforce)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/fuzzyforceConfig.cmake.in
  ${PROJECT_BINARY_DIR}/fuzzyforceConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fuzzyforce)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fuzzyforceConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fuzzyforceConfig.cmake
  ${PROJECT_BINARY_DIR}/fuzzyforceConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fuzzyforce)

if(FUZZYFORCE_PYTHON)
  add_subdirectory(python)
endif()
if(FUZZYFORCE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FUZZYFORCE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FUZZYFORCE_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
