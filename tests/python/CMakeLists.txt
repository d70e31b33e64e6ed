# pytest suites of the Python module, one ctest per file; skipped when the module is not built.
if(NOT TARGET suspsim_python)
  return()
endif()

file(GLOB SUSPSIM_PYTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
if(NOT SUSPSIM_PYTESTS)
  message(FATAL_ERROR "no Python tests (tests/python/test_*.py) found: the loop below would add no test")
endif()
foreach(file ${SUSPSIM_PYTESTS})
  get_filename_component(stem ${file} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${stem})
  add_test(NAME python.${name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
  set_tests_properties(python.${name} PROPERTIES
    TIMEOUT 300 LABELS python
    ENVIRONMENT "SUSPSIM_FAIL_ON_SKIP=1;PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_BINARY_DIR}/python;SUSPSIM_CLI=$<TARGET_FILE:suspsim_cli>;SUSPSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
endforeach()
