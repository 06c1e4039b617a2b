# Built only with clang and -DFUZZYFORCE_BUILD_FUZZ=ON (scripts/fuzz.sh).
add_executable(scenario_fuzz scenario_fuzz.cpp)
target_link_libraries(scenario_fuzz PRIVATE fuzzyforce)
target_compile_options(scenario_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
