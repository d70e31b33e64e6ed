# examples/c: the C interfaces driven from C (compiled as C99).
#   ecu_controller  the controller from its gains, stepped on a measured state: links the core
#                   library alone, as a controller on an ECU would
#   run_scenario    a whole closed loop from a scenario file (plant_c.h + controller_c.h): the
#                   scenario layer
function(suspsim_c_example name source library)
  add_executable(${name} ${source})
  get_filename_component(stem ${source} NAME_WE)
  set_target_properties(${name} PROPERTIES OUTPUT_NAME ${stem}
                        C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                        LINKER_LANGUAGE CXX)
  target_link_libraries(${name} PRIVATE ${library} m)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic
                         $<$<BOOL:${SUSPSIM_WERROR}>:-Werror>)
endfunction()

suspsim_c_example(suspsim_ecu_controller_c ecu_controller.c suspsim_core)
suspsim_c_example(suspsim_run_scenario_c run_scenario.c suspsim_io)
