find_package(benchmark REQUIRED)
file(GLOB SUSPSIM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
add_executable(suspsim_bench ${SUSPSIM_BENCH_SOURCES})
target_link_libraries(suspsim_bench PRIVATE suspsim suspsim_warnings benchmark::benchmark_main fmt::fmt)

# a table of whole runs, timed alternately (see the file's header)
add_executable(suspsim_chain_ratio chain_ratio.cc)
target_link_libraries(suspsim_chain_ratio PRIVATE suspsim suspsim_warnings fmt::fmt)

# a table of what a whole run costs beyond its integration, timed alternately (see the file)
add_executable(suspsim_stream_ratio stream_ratio.cc)
target_link_libraries(suspsim_stream_ratio PRIVATE suspsim suspsim_warnings fmt::fmt)
target_compile_definitions(suspsim_stream_ratio PRIVATE
  SUSPSIM_CLI_PATH="$<TARGET_FILE:suspsim_cli>" SUSPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(suspsim_stream_ratio suspsim_cli)
