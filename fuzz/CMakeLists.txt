# Built only with clang and -DFUZZYFORCE_BUILD_FUZZ=ON (scripts/fuzz.sh).
add_executable(scenario_fuzz scenario_fuzz.cpp)
# only the scenario layer and the layers below it (what the loader links): the fuzz build
# compiles no study, view or front end
target_link_libraries(scenario_fuzz PRIVATE ff_scenario)
target_compile_options(scenario_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
