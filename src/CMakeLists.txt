# The library in layers, each a target of its own, each linking only what it needs; a layer
# includes only the layers below it (checked by tests/cli's layers test):
#
#   suspsim_core    base/ vehicle/ road/ sensing/ actuation/ estimation/ control/
#                   simulation/ analysis/ scenario/ and the C controller interface: the half
#                   car, roads, sensors, actuation and faults, the Kalman filter, controllers,
#                   the loop that owns time, metrics and comfort, the scenario; Boost.Odeint, Eigen
#                   and fmt, and SLICOT (with LAPACK) for the Riccati equation of the filter's
#                   design only (the filter's update is Eigen alone)
#   suspsim_io      io/: scenario files (toml++), summaries (JSON), trajectories in HDF5
#                   (libhdf5, serial, C API), RunCase, the C interface's scenario functions
#   suspsim_report  report/: the paper reproduction, its gnuplot figures, the HTML report
#   suspsim_sweep   sweep/: studies on oneTBB
#
# suspsim (suspsim::suspsim) is all of them. The sources are listed, not globbed: a file added
# to a folder is added here, in the layer it belongs to.

function(suspsim_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;PUBLIC;PRIVATE")
  add_library(${name} STATIC ${arg_SOURCES})
  string(REPLACE "suspsim_" "" short ${name})
  add_library(suspsim::${short} ALIAS ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${short})
  target_include_directories(${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_features(${name} PUBLIC cxx_std_20)
  target_link_libraries(${name} PUBLIC ${arg_PUBLIC} PRIVATE suspsim_warnings ${arg_PRIVATE})
endfunction()

suspsim_layer(suspsim_core
  SOURCES
    base/validation_error.cc
    actuation/actuation.cc actuation/actuator_fault.cc vehicle/half_car.cc vehicle/plant_physics.cc
    vehicle/half_car_model.cc vehicle/quarter_car.cc vehicle/full_car.cc
    road/road.cc road/road_segments.cc road/measured_road.cc road/two_track.cc
    sensing/vehicle_sensors.cc sensing/corner_sensors.cc sensing/corner_sensor_truth.cc
    estimation/kalman_design.cc estimation/riccati.cc
    estimation/corner_kalman_design.cc
    control/controller_config.cc control/fuzzy_basis.cc control/prescribed_performance.cc
    control/lq_frontier.cc control/lqr_design.cc
    control/controllers/adaptive_fuzzy_ppf.cc control/controllers/afppf_ftc.cc
    control/controllers/backstepping.cc control/controllers/backstepping_ppf.cc
    control/controllers/external_controller.cc control/controllers/hook_damping.cc
    control/controllers/lqr.cc control/controllers/plugin_law.cc
    simulation/closed_loop_messages.cc analysis/comfort.cc simulation/csv_writer.cc
    simulation/half_car_blocks.cc analysis/metrics.cc scenario/scenario.cc
    analysis/column_metrics.cc analysis/saturation_episodes.cc simulation/vehicle_columns.cc
    simulation/simulation_validate.cc simulation/simulator.cc
    c_api/c_api_convert.cc c_api/c_api_error.cc c_api/controller_c.cc
  PUBLIC Boost::headers Eigen3::Eigen
  PRIVATE fmt::fmt ${SUSPSIM_SLICOT_LIBRARY} ${CMAKE_DL_LIBS})

suspsim_layer(suspsim_io
  SOURCES
    io/builtin_scenarios.cc io/column_units.cc io/hdf5_api.cc io/hdf5_trajectory.cc io/output.cc
    io/run_case.cc io/vehicle_case.cc
    io/scenario_edit.cc io/scenario_io.cc io/scenario_overrides.cc
    c_api/controller_c_scenario.cc c_api/plant_c.cc
  PUBLIC suspsim_core
  PRIVATE fmt::fmt tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# the version the HDF5 files name as their writer
target_compile_definitions(suspsim_io PRIVATE SUSPSIM_VERSION="${PROJECT_VERSION}")
# libhdf5 is loaded on first use (io/hdf5_api.h), not linked: only its headers at build time,
# and the path of the shared library itself (not the -dev symlink) to open at run time.
file(REAL_PATH "${HDF5_C_LIBRARY_hdf5}" SUSPSIM_HDF5_SHARED_LIBRARY)
target_include_directories(suspsim_io SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(suspsim_io PRIVATE ${HDF5_DEFINITIONS}
                           SUSPSIM_HDF5_LIBRARY="${SUSPSIM_HDF5_SHARED_LIBRARY}")

suspsim_layer(suspsim_report
  SOURCES report/figures.cc report/frontier_tables.cc report/gnuplot_process.cc report/paper.cc
    report/paper_outputs.cc report/controller_style.cc report/html_report.cc
    report/html_time_series.cc report/html_paper.cc report/html_run.cc
    ${suspsim_html_assets_source}
  PUBLIC suspsim_io
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(suspsim_report PRIVATE SUSPSIM_VERSION="${PROJECT_VERSION}")
# the assets are single string literals longer than ISO C's guaranteed minimum length
set_source_files_properties(${suspsim_html_assets_source} PROPERTIES
                            COMPILE_OPTIONS "-Wno-overlength-strings")

suspsim_layer(suspsim_sweep
  SOURCES
    sweep/draws.cc sweep/engine.cc sweep/progress.cc sweep/runs_csv.cc sweep/statistics.cc
    sweep/study.cc sweep/summary.cc sweep/sweep_figures.cc sweep/sweep_output.cc
    sweep/sweep_trajectories.cc sweep/league.cc sweep/sweep_html.cc
    sweep/league_html.cc
  PUBLIC suspsim_report
  PRIVATE fmt::fmt tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json TBB::tbb)

add_library(suspsim INTERFACE)
add_library(suspsim::suspsim ALIAS suspsim)
target_link_libraries(suspsim INTERFACE suspsim_core suspsim_io suspsim_report suspsim_sweep)

# Every .cc under src/ must be in a layer above: a file left out would silently not be built.
file(GLOB_RECURSE suspsim_all_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
foreach(layer suspsim_core suspsim_io suspsim_report suspsim_sweep)
  get_target_property(listed ${layer} SOURCES)
  foreach(f IN LISTS listed)
    list(REMOVE_ITEM suspsim_all_sources ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  endforeach()
endforeach()
if(suspsim_all_sources)
  message(FATAL_ERROR "sources in no layer of src/CMakeLists.txt: ${suspsim_all_sources}")
endif()
