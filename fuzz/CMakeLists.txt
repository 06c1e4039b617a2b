# Built only with clang and -DFUZZYFORCE_BUILD_FUZZ=ON (scripts/fuzz.sh). Each target links only
# the layers its reader needs: the fuzz build compiles no study, view or front end.
function(ff_fuzz_target name layer)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${layer})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()
# the scenario loader and the layers below it (what the loader links)
ff_fuzz_target(scenario_fuzz ff_scenario)
# the URDF reader (urdfdom) and the chain building: the model layer
ff_fuzz_target(urdf_fuzz ff_model)
# the workpiece files: the geometry layer
ff_fuzz_target(stl_fuzz ff_geometry)
ff_fuzz_target(heightfield_fuzz ff_geometry)
