find_package(benchmark REQUIRED)
file(GLOB SUSPSIM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
add_executable(suspsim_bench ${SUSPSIM_BENCH_SOURCES})
target_link_libraries(suspsim_bench PRIVATE suspsim suspsim_warnings benchmark::benchmark_main)

# a table of whole runs, timed alternately (see the file's header)
add_executable(suspsim_chain_ratio chain_ratio.cc)
target_link_libraries(suspsim_chain_ratio PRIVATE suspsim suspsim_warnings fmt::fmt)
