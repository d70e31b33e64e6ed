# Warnings (and sanitizers) as an INTERFACE target linked PRIVATE into every project target.
add_library(suspsim_warnings INTERFACE)
target_compile_options(suspsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                  -Wconversion -Wno-sign-conversion)
if(SUSPSIM_WERROR)
  target_compile_options(suspsim_warnings INTERFACE -Werror)
endif()
# Sanitizers apply to every target of the build (add_compile_options, not the interface target),
# so that inline code of the headers and the test framework are instrumented alike.
# -fno-sanitize-recover=all: the first UBSan finding aborts the test, so a report cannot scroll
# by in a passing run.
if(SUSPSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# The fuzz preset: the library is instrumented for coverage (fuzzer-no-link) and checked by
# ASan + UBSan; only the drivers in fuzz/ link libFuzzer's main.
if(SUSPSIM_BUILD_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
