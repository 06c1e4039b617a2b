# The layers keep their direction: a source of a layer that includes a header of a layer above
# it must fail to compile (its staged include tree does not hold that header), and the same
# source including a header of a layer below must compile. Each probe compiles one include with
# the layer's own include directories, the way the layer's sources are compiled.
set(FF_PROBE_DIR ${CMAKE_CURRENT_LIST_DIR})
get_target_property(FF_EIGEN_INCLUDES Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
# ff_layer_probe(NAME AREAS area... HEADER header EXPECT compiles|fails)
function(ff_layer_probe name)
  cmake_parse_arguments(P "" "HEADER;EXPECT" "AREAS" ${ARGN})
  set(includes ${FF_EIGEN_INCLUDES})
  foreach(area ${P_AREAS})
    list(APPEND includes ${CMAKE_BINARY_DIR}/layers/${area})
  endforeach()
  string(REPLACE ";" "|" includes "${includes}")
  add_test(NAME layers.${name}
    COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} "-DINCLUDES=${includes}"
      -DHEADER=${P_HEADER} -DEXPECT=${P_EXPECT} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/probes/${name}
      -P ${FF_PROBE_DIR}/probe.cmake)
endfunction()

# model sees core only; sim sees everything below it but not scenario; io does not see sim
ff_layer_probe(model_sees_core AREAS model core HEADER fuzzyforce/core/types.hpp EXPECT compiles)
ff_layer_probe(model_cannot_see_sim AREAS model core
  HEADER fuzzyforce/sim/simulator.hpp EXPECT fails)
ff_layer_probe(contact_cannot_see_control AREAS contact core
  HEADER fuzzyforce/control/controller.hpp EXPECT fails)
ff_layer_probe(io_cannot_see_sim AREAS io core HEADER fuzzyforce/sim/simulator.hpp EXPECT fails)
set(FF_SIM_AREAS sim control contact geometry trajectory io model fuzzy core)
ff_layer_probe(sim_sees_its_layers AREAS ${FF_SIM_AREAS}
  HEADER fuzzyforce/sim/simulator.hpp EXPECT compiles)
ff_layer_probe(sim_cannot_see_scenario AREAS ${FF_SIM_AREAS}
  HEADER fuzzyforce/scenario/loader.hpp EXPECT fails)
ff_layer_probe(scenario_cannot_see_report AREAS scenario ${FF_SIM_AREAS}
  HEADER fuzzyforce/report/reproduce.hpp EXPECT fails)
# trajectory projects onto a surface (geometry) and sees nothing above it
ff_layer_probe(trajectory_sees_geometry AREAS trajectory geometry core
  HEADER fuzzyforce/geometry/surface.hpp EXPECT compiles)
ff_layer_probe(trajectory_cannot_see_sim AREAS trajectory geometry core
  HEADER fuzzyforce/sim/simulator.hpp EXPECT fails)
ff_layer_probe(geometry_cannot_see_trajectory AREAS geometry core
  HEADER fuzzyforce/trajectory/trajectory.hpp EXPECT fails)
# view (the HTML pages) sits on scenario: it sees the scenario and everything below, not the
# studies that use it (report, sweep); scenario does not see view
set(FF_VIEW_AREAS view scenario ${FF_SIM_AREAS})
ff_layer_probe(view_sees_its_layers AREAS ${FF_VIEW_AREAS}
  HEADER fuzzyforce/view/run_view.hpp EXPECT compiles)
ff_layer_probe(view_cannot_see_report AREAS ${FF_VIEW_AREAS}
  HEADER fuzzyforce/report/reproduce.hpp EXPECT fails)
ff_layer_probe(view_cannot_see_sweep AREAS ${FF_VIEW_AREAS}
  HEADER fuzzyforce/sweep/spec.hpp EXPECT fails)
ff_layer_probe(scenario_cannot_see_view AREAS scenario ${FF_SIM_AREAS}
  HEADER fuzzyforce/view/run_view.hpp EXPECT fails)
