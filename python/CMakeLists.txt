# The Python module `suspsim`: a pure-Python package (python/suspsim/) around the pybind11
# extension `suspsim._suspsim` (python/src/). Built into ${CMAKE_BINARY_DIR}/python/suspsim, so
#   PYTHONPATH=build/<preset>/python /usr/bin/python3 -c 'import suspsim'
# works without installing. Debian's /usr/bin/python3 is preferred over whatever python3 comes
# first on PATH (its numpy and pybind11 are the ones the setup script installs).

if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the module")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG QUIET)

set(suspsim_python_default OFF)
if(pybind11_FOUND AND NOT SUSPSIM_SANITIZE)
  set(suspsim_python_default ON)
endif()
option(SUSPSIM_BUILD_PYTHON "Build the Python module (needs pybind11; off in sanitized builds)"
       ${suspsim_python_default})
if(NOT SUSPSIM_BUILD_PYTHON)
  return()
endif()
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "SUSPSIM_BUILD_PYTHON is ON but pybind11 was not found (apt install pybind11-dev)")
endif()

# The extension is a shared object, so the static library it links must be position independent.
# -fno-semantic-interposition keeps GCC inlining and calling the library's functions directly, as
# without -fPIC (no symbol of a static library is interposed).
foreach(layer suspsim_core suspsim_io suspsim_report suspsim_sweep)
  set_target_properties(${layer} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${layer} PRIVATE -fno-semantic-interposition)
endforeach()

set(SUSPSIM_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/suspsim)
pybind11_add_module(suspsim_python MODULE
  src/module.cc src/paper_bindings.cc src/python_controller.cc src/result_dict.cc
  src/scenario_bindings.cc src/simulate_bindings.cc src/sweep_bindings.cc)
target_link_libraries(suspsim_python PRIVATE suspsim suspsim_warnings fmt::fmt)
set_target_properties(suspsim_python PROPERTIES
  OUTPUT_NAME _suspsim
  LIBRARY_OUTPUT_DIRECTORY ${SUSPSIM_PYTHON_PACKAGE_DIR})
target_compile_definitions(suspsim_python PRIVATE SUSPSIM_VERSION="${PROJECT_VERSION}")

# The pure-Python part, copied next to the extension whenever it changes.
file(GLOB SUSPSIM_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/suspsim/*.py)
foreach(py ${SUSPSIM_PY_FILES})
  get_filename_component(name ${py} NAME)
  configure_file(${py} ${SUSPSIM_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
endforeach()

set(SUSPSIM_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Install folder of the Python package, relative to the prefix")
install(TARGETS suspsim_python LIBRARY DESTINATION ${SUSPSIM_PYTHON_INSTALL_DIR}/suspsim
        COMPONENT python)
install(FILES ${SUSPSIM_PY_FILES} DESTINATION ${SUSPSIM_PYTHON_INSTALL_DIR}/suspsim
        COMPONENT python)
