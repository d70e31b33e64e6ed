# Plugins that fail in each way a plugin can (faulty_plugin.c), for tests/unit/plugin_test.cc.
foreach(fault 1 2 3 4 5 6)
  add_library(suspsim_faulty_plugin_${fault} MODULE faulty_plugin.c)
  set_target_properties(suspsim_faulty_plugin_${fault} PROPERTIES
                        OUTPUT_NAME faulty_plugin_${fault} C_STANDARD 99 C_STANDARD_REQUIRED ON
                        C_EXTENSIONS OFF)
  target_compile_definitions(suspsim_faulty_plugin_${fault} PRIVATE FAULT=${fault})
  target_include_directories(suspsim_faulty_plugin_${fault} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(suspsim_faulty_plugin_${fault} PRIVATE m)
  add_dependencies(suspsim_tests suspsim_faulty_plugin_${fault})
endforeach()
add_dependencies(suspsim_tests suspsim_skyhook_plugin)
target_compile_definitions(suspsim_tests PRIVATE
  SUSPSIM_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  SUSPSIM_SKYHOOK_PLUGIN="$<TARGET_FILE:suspsim_skyhook_plugin>")
