# ctest script: install the build tree into WORK/prefix, build and run the consumer against it,
# run the installed CLI and, when built, import the installed Python module.
set(prefix ${WORK}/prefix)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${ARGN}\n${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}")
  endif()
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f lib/cmake/suspsim/suspsimConfig.cmake lib/cmake/suspsim/suspsimConfigVersion.cmake
          lib/cmake/suspsim/suspsimTargets.cmake include/suspsim/scenario/scenario.h
          include/suspsim/controller_c.h bin/suspsim)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

run(${CMAKE_COMMAND} -S ${CONSUMER} -B ${WORK}/consumer-build -G ${GENERATOR}
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK}/consumer-build)
run(${WORK}/consumer-build/consumer ${SCENARIO})
run(${WORK}/consumer-build/consumer_c)
run(${prefix}/bin/suspsim --version)
if(WITH_PYTHON)
  set(ENV{PYTHONPATH} ${prefix}/${PYTHON_DIR})
  run(${PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_installed_python.py ${SCENARIO})
endif()
