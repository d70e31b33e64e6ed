# The C interface: unit checks in C, and the C example against `suspsim run`.

add_executable(suspsim_c_api_test c_api_test.c)
set_target_properties(suspsim_c_api_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      C_EXTENSIONS OFF LINKER_LANGUAGE CXX)
target_link_libraries(suspsim_c_api_test PRIVATE suspsim m)
target_compile_options(suspsim_c_api_test PRIVATE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${SUSPSIM_WERROR}>:-Werror>)
add_test(NAME c_api.unit COMMAND suspsim_c_api_test ${PROJECT_SOURCE_DIR})
set_tests_properties(c_api.unit PROPERTIES TIMEOUT 60 LABELS c_api)

# The ECU example: the controller from its gains, on the core library alone (its link line has
# nothing else, so a use of the scenario layer would not link).
add_test(NAME c_api.ecu_controller_example COMMAND suspsim_ecu_controller_c)
set_tests_properties(c_api.ecu_controller_example PROPERTIES TIMEOUT 60 LABELS c_api)

add_executable(suspsim_compare_csv compare_csv.cc)
target_link_libraries(suspsim_compare_csv PRIVATE suspsim_warnings)

# Tolerance: every shared column (t_s, the 8 states, Fv_cmd_N, Fpsi_cmd_Nm) within 1e-6 of the
# column's peak |value| (+1e-12 absolute). The CLI integrates with Dormand-Prince (rtol 1e-9),
# the example with RK4 at the scenario's fixed_step_s, and both CSVs print 10 digits. On the
# measured road the two integrators differ by up to 1e-5 relative (Dormand-Prince vs RK4 on the
# interpolated profile, whatever the loop), so that case runs the CLI with RK4 too.
foreach(case IN ITEMS paper:scenario bump:scenario physical_fault:scenario measured_road:rk4)
  string(REPLACE ":" ";" case "${case}")
  list(GET case 0 name)
  list(GET case 1 integrator)
  if(integrator STREQUAL "scenario")
    set(integrator "")
  endif()
  add_test(NAME c_api.example_vs_cli.${name}
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:suspsim_cli>
                   -DEXAMPLE=$<TARGET_FILE:suspsim_run_scenario_c>
                   -DCOMPARE=$<TARGET_FILE:suspsim_compare_csv>
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/${name}.toml -DPERIOD=0.001
                   -DINTEGRATOR=${integrator}
                   -DREL_TOL=1e-6 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/example_vs_cli.cmake)
  set_tests_properties(c_api.example_vs_cli.${name} PROPERTIES TIMEOUT 120 LABELS c_api)
endforeach()

# ASan replaces operator new itself; the count is meaningful only without it.
if(NOT SUSPSIM_SANITIZE)
  add_executable(suspsim_c_api_alloc_test c_api_alloc_test.cc)
  target_link_libraries(suspsim_c_api_alloc_test PRIVATE suspsim suspsim_warnings)
  add_test(NAME c_api.no_allocation COMMAND suspsim_c_api_alloc_test)
  set_tests_properties(c_api.no_allocation PROPERTIES TIMEOUT 60 LABELS c_api)
endif()
