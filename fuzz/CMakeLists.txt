# libFuzzer targets (clang only): cmake --preset fuzz && cmake --build --preset fuzz.
# The library itself is instrumented by cmake/SuspsimWarnings.cmake when SUSPSIM_BUILD_FUZZERS
# is on (-fsanitize=fuzzer-no-link,address,undefined); here only the drivers link libFuzzer.
# scripts/test.sh runs them side by side for 60 s on the seed corpus; docs/reliability.md has the numbers.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SUSPSIM_BUILD_FUZZERS needs clang (libFuzzer); use the fuzz preset")
endif()

function(suspsim_add_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE suspsim suspsim_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  # Relative paths in the scenario seeds (road.csv_path) resolve against scenarios/.
  target_compile_definitions(${name} PRIVATE SUSPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

suspsim_add_fuzzer(fuzz_scenario)
suspsim_add_fuzzer(fuzz_road)
suspsim_add_fuzzer(fuzz_study)
