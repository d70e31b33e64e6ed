# examples/plugin: a controller as a shared library (suspsim/plugin.h), compiled as C99 against
# that header alone. tests/plugin runs it against the built-in skyhook.
add_library(suspsim_skyhook_plugin MODULE skyhook_plugin.c)
set_target_properties(suspsim_skyhook_plugin PROPERTIES OUTPUT_NAME skyhook_plugin
                      C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_include_directories(suspsim_skyhook_plugin PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_compile_options(suspsim_skyhook_plugin PRIVATE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${SUSPSIM_WERROR}>:-Werror>)
