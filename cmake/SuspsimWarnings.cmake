# Warnings (and sanitizers) as an INTERFACE target linked PRIVATE into every project target.
add_library(suspsim_warnings INTERFACE)
target_compile_options(suspsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                  -Wconversion -Wno-sign-conversion)
if(SUSPSIM_WERROR)
  target_compile_options(suspsim_warnings INTERFACE -Werror)
endif()
if(SUSPSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
