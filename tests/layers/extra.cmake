# The layers keep their direction, for every layer and every other layer, generated from the
# layer graph that cmake/layers.cmake records from each ff_layer's DEPS (so a new layer or a new
# dependency is probed without editing this file):
# - <area>_sees_its_layers: every public header of the layer compiles with the layer's own
#   include directories (its staged tree and those of the layers it depends on), the way the
#   layer's sources are compiled: a header that needs a layer it does not link fails here;
# - <area>_cannot_see_<other>: a header of any layer the layer does not depend on (above it or
#   beside it) is not found with those include directories ("No such file or directory").
set(FF_PROBE_DIR ${CMAKE_CURRENT_LIST_DIR})
get_target_property(FF_EIGEN_INCLUDES Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
# ff_layer_probe(NAME AREAS area... HEADERS header... EXPECT compiles|fails)
function(ff_layer_probe name)
  cmake_parse_arguments(P "" "EXPECT" "AREAS;HEADERS" ${ARGN})
  set(includes ${FF_EIGEN_INCLUDES})
  foreach(area ${P_AREAS})
    list(APPEND includes ${CMAKE_BINARY_DIR}/layers/${area})
  endforeach()
  string(REPLACE ";" "|" includes "${includes}")
  string(REPLACE ";" "|" headers "${P_HEADERS}")
  add_test(NAME layers.${name}
    COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} "-DINCLUDES=${includes}"
      "-DHEADERS=${headers}" -DEXPECT=${P_EXPECT} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/probes/${name}
      -P ${FF_PROBE_DIR}/probe.cmake)
endfunction()

set(FF_INCLUDE_ROOT ${PROJECT_SOURCE_DIR}/include)
foreach(layer ${FF_LAYERS})
  get_property(area GLOBAL PROPERTY FF_LAYER_AREA_${layer})
  get_property(areas GLOBAL PROPERTY FF_LAYER_AREAS_${layer})
  file(GLOB_RECURSE headers RELATIVE ${FF_INCLUDE_ROOT} ${FF_INCLUDE_ROOT}/fuzzyforce/${area}/*.hpp)
  list(SORT headers)
  if(NOT headers)
    message(FATAL_ERROR "layer ${layer}: no headers in include/fuzzyforce/${area}/")
  endif()
  ff_layer_probe(${area}_sees_its_layers AREAS ${areas} HEADERS ${headers} EXPECT compiles)
  foreach(other ${FF_LAYERS})
    get_property(other_area GLOBAL PROPERTY FF_LAYER_AREA_${other})
    if(NOT other_area IN_LIST areas)
      file(GLOB other_headers RELATIVE ${FF_INCLUDE_ROOT} ${FF_INCLUDE_ROOT}/fuzzyforce/${other_area}/*.hpp)
      list(SORT other_headers)
      list(GET other_headers 0 other_header)
      ff_layer_probe(${area}_cannot_see_${other_area} AREAS ${areas} HEADERS ${other_header}
        EXPECT fails)
    endif()
  endforeach()
endforeach()
