# ff_layer(NAME AREA area [DEPS layer...] [PRIVATE_DEPS target...])
# One layer of the library: the sources src/<area>/*.cpp (none: header-only), the headers
# include/fuzzyforce/<area>/. The layer's include directory is a staged tree,
# ${CMAKE_BINARY_DIR}/layers/<area>/fuzzyforce/<area> -> include/fuzzyforce/<area>, so its
# sources and headers see only their own area and the areas of the layers in DEPS (and theirs).
set(FF_LAYERS "")
function(ff_layer name)
  cmake_parse_arguments(L "" "AREA" "DEPS;PRIVATE_DEPS" ${ARGN})
  set(stage ${CMAKE_BINARY_DIR}/layers/${L_AREA})
  file(MAKE_DIRECTORY ${stage}/fuzzyforce)
  if(NOT EXISTS ${stage}/fuzzyforce/${L_AREA})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/fuzzyforce/${L_AREA}
      ${stage}/fuzzyforce/${L_AREA} SYMBOLIC)
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${L_AREA}/*.cpp)
  if(sources)
    add_library(${name} STATIC ${sources})
    target_include_directories(${name} PUBLIC
      $<BUILD_INTERFACE:${stage}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${name} PUBLIC Eigen3::Eigen Threads::Threads ${L_DEPS})
    if(L_PRIVATE_DEPS)
      target_link_libraries(${name} PRIVATE ${L_PRIVATE_DEPS})
    endif()
    target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
    set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE
      $<BUILD_INTERFACE:${stage}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${name} INTERFACE Eigen3::Eigen Threads::Threads ${L_DEPS})
  endif()
  add_library(fuzzyforce::${name} ALIAS ${name})
  # the areas this layer sees (its own and those of its DEPS, transitively), for the layer probes
  # (tests/layers/extra.cmake), which are generated from this graph
  set(areas ${L_AREA})
  foreach(dep ${L_DEPS})
    get_property(dep_areas GLOBAL PROPERTY FF_LAYER_AREAS_${dep})
    list(APPEND areas ${dep_areas})
  endforeach()
  list(REMOVE_DUPLICATES areas)
  set_property(GLOBAL PROPERTY FF_LAYER_AREA_${name} ${L_AREA})
  set_property(GLOBAL PROPERTY FF_LAYER_AREAS_${name} ${areas})
  set(FF_LAYERS ${FF_LAYERS} ${name} PARENT_SCOPE)
endfunction()
