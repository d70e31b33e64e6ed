# examples/c: the controller core of controller_c.h driven from C (compiled as C99).
add_executable(suspsim_run_scenario_c run_scenario.c)
set_target_properties(suspsim_run_scenario_c PROPERTIES OUTPUT_NAME run_scenario
                      C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                      LINKER_LANGUAGE CXX)
target_link_libraries(suspsim_run_scenario_c PRIVATE suspsim m)
target_compile_options(suspsim_run_scenario_c PRIVATE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${SUSPSIM_WERROR}>:-Werror>)
