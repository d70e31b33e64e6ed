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

add_subdirectory(cli)
add_subdirectory(c_api)
add_subdirectory(python)
add_subdirectory(install)
add_subdirectory(independent)
