cmake_minimum_required(VERSION 3.25)
project(suspsim VERSION 0.1.0 DESCRIPTION "Half-car active suspension simulator and controllers"
        LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SUSPSIM_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(SUSPSIM_BUILD_BENCHMARKS "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(SUSPSIM_WERROR "Treat warnings as errors" OFF)
option(SUSPSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SUSPSIM_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only)" OFF)

include(cmake/SuspsimWarnings.cmake)

find_package(fmt 9 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Odeint
# SLICOT (Debian's libslicot-dev, linked with LAPACK and BLAS): the Riccati equation of the
# Kalman filter's design (src/estimation/riccati.cc).
find_library(SUSPSIM_SLICOT_LIBRARY NAMES slicot REQUIRED)
# Debian's serial libhdf5 (libhdf5-dev), C API: trajectories as HDF5 files (io layer, PRIVATE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(TBB REQUIRED)        # oneTBB: the threads of `suspsim sweep` (library, PRIVATE)
find_package(MPI COMPONENTS CXX)  # optional: `mpirun suspsim sweep` (CLI only, docs/sweeps.md)

# ---- the library, in layers (src/CMakeLists.txt) -------------------------------------------
include(cmake/SuspsimHtmlAssets.cmake)  # report.html's browser code, from web/
add_subdirectory(src)

# ---- the command-line tool -----------------------------------------------------------------
# `suspsim` does not link MPI, whose libraries cost about 2 ms of every process start. Launched
# by mpirun, it hands over to `suspsim-mpi` next to it (the same commands, with the MPI glue of
# apps/suspsim/mpi_sweep.cc; mpi_sweep.h).
add_library(suspsim_cli_commands OBJECT
  apps/suspsim/main.cc apps/suspsim/dump_command.cc apps/suspsim/paper_command.cc
  apps/suspsim/run_command.cc apps/suspsim/sweep_command.cc apps/suspsim/compare_command.cc)
target_link_libraries(suspsim_cli_commands PRIVATE suspsim suspsim_warnings fmt::fmt CLI11::CLI11
                                                   nlohmann_json::nlohmann_json)
add_executable(suspsim_cli apps/suspsim/mpi_sweep.cc)
set_target_properties(suspsim_cli PROPERTIES OUTPUT_NAME suspsim)
target_link_libraries(suspsim_cli PRIVATE suspsim_cli_commands suspsim suspsim_warnings fmt::fmt
                                          CLI11::CLI11 nlohmann_json::nlohmann_json)
if(MPI_CXX_FOUND)
  add_executable(suspsim_cli_mpi apps/suspsim/mpi_sweep.cc)
  set_target_properties(suspsim_cli_mpi PROPERTIES OUTPUT_NAME suspsim-mpi)
  target_link_libraries(suspsim_cli_mpi PRIVATE suspsim_cli_commands suspsim suspsim_warnings
                                                fmt::fmt CLI11::CLI11 nlohmann_json::nlohmann_json
                                                MPI::MPI_CXX)
  target_compile_definitions(suspsim_cli_mpi PRIVATE SUSPSIM_HAVE_MPI=1)
  add_dependencies(suspsim_cli suspsim_cli_mpi)  # built together: `suspsim` hands over to it
endif()

add_subdirectory(python)
add_subdirectory(examples)

if(SUSPSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SUSPSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SUSPSIM_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

include(cmake/SuspsimInstall.cmake)
