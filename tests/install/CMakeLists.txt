# Install-and-consume: `cmake --install` into a temporary prefix, then configure, build and run
# a tiny project (consumer/) that finds the package with find_package(suspsim). Needs the
# whole build first (ctest runs after `cmake --build`).
# SUSPSIM_INSTALL is defined later (cmake/SuspsimInstall.cmake). A sanitized library cannot be
# linked by a consumer built without the sanitizers, so the sanitized build skips this test.
if((DEFINED SUSPSIM_INSTALL AND NOT SUSPSIM_INSTALL) OR SUSPSIM_SANITIZE)
  return()
endif()
add_test(NAME install.consume
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -DCXX=${CMAKE_CXX_COMPILER}
                 -DPYTHON=${Python_EXECUTABLE}
                 -DPYTHON_DIR=${SUSPSIM_PYTHON_INSTALL_DIR}
                 -DWITH_PYTHON=$<TARGET_EXISTS:suspsim_python>
                 -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/bump.toml
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(install.consume PROPERTIES TIMEOUT 600 LABELS install RUN_SERIAL TRUE)
