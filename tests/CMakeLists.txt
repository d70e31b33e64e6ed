find_package(GTest REQUIRED)
include(GoogleTest)

# All unit and regression tests in one executable (one link on a 2-core machine).
file(GLOB SUSPSIM_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/regression/*_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cc)
add_executable(suspsim_tests ${SUSPSIM_TEST_SOURCES})
target_include_directories(suspsim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# hdf5::hdf5: the HDF5 files read back through the C API (tests/support/hdf5_reader.h)
target_link_libraries(suspsim_tests PRIVATE suspsim suspsim_warnings Eigen3::Eigen GTest::gtest_main GTest::gmock
                                            fmt::fmt nlohmann_json::nlohmann_json hdf5::hdf5)
target_compile_definitions(suspsim_tests PRIVATE
  SUSPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(suspsim_tests DISCOVERY_TIMEOUT 60)

# The linear-quadratic design against scipy's solve_continuous_are: the gtest LqrDesignJson
# writes the design's matrices (fixture setup), tests/python/lqr_scipy_check.py compares X and K
# to 1e-9 relative and fails on a mismatch or a missing file.
add_test(NAME independent.lqr_design_json
         COMMAND suspsim_tests --gtest_filter=LqrDesignJson.*)
set_tests_properties(independent.lqr_design_json PROPERTIES
  TIMEOUT 60 LABELS independent FIXTURES_SETUP lqr_design_json
  ENVIRONMENT "SUSPSIM_LQR_JSON=${CMAKE_CURRENT_BINARY_DIR}/lqr_design.json")
add_test(NAME independent.lqr_scipy
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/lqr_scipy_check.py
                 ${CMAKE_CURRENT_BINARY_DIR}/lqr_design.json)
set_tests_properties(independent.lqr_scipy PROPERTIES
  TIMEOUT 120 LABELS independent FIXTURES_REQUIRED lqr_design_json
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# The vehicle models' undamped eigenfrequencies against numpy: the gtest writes them with the
# models' M and K (fixture setup), tests/python/modal_numpy_check.py compares to 1e-9 relative.
add_test(NAME independent.modal_json
         COMMAND suspsim_tests --gtest_filter=VehicleModels.UndampedEigenfrequencies)
set_tests_properties(independent.modal_json PROPERTIES
  TIMEOUT 60 LABELS independent FIXTURES_SETUP modal_json
  ENVIRONMENT "SUSPSIM_MODAL_JSON=${CMAKE_CURRENT_BINARY_DIR}/modal.json")
add_test(NAME independent.modal_numpy
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/modal_numpy_check.py
                 ${CMAKE_CURRENT_BINARY_DIR}/modal.json)
set_tests_properties(independent.modal_numpy PROPERTIES
  TIMEOUT 60 LABELS independent FIXTURES_REQUIRED modal_json
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

add_subdirectory(plugin)
add_subdirectory(cli)
add_subdirectory(c_api)
add_subdirectory(python)
add_subdirectory(install)
add_subdirectory(independent)
add_subdirectory(browser)
