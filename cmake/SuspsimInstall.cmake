# Install rules: the library, its headers, the CLI and a CMake package, so that a consumer
# writes find_package(suspsim) and links suspsim::suspsim. The Python module installs itself
# (python/CMakeLists.txt). Included last from the root CMakeLists.txt, when every target and its
# link libraries are known.

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(SUSPSIM_INSTALL "Generate the install rules" ${PROJECT_IS_TOP_LEVEL})
if(NOT SUSPSIM_INSTALL)
  return()
endif()

set(SUSPSIM_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/suspsim
    CACHE STRING "Install folder of suspsimConfig.cmake, relative to the prefix")

# The layers (src/CMakeLists.txt) and the umbrella suspsim. suspsim_warnings is linked PRIVATE
# into the static libraries, so it appears (link-only, without its compile options) in the
# exported link interface and must be exported with them.
set(SUSPSIM_LAYERS suspsim_core suspsim_io suspsim_report suspsim_sweep)
install(TARGETS suspsim ${SUSPSIM_LAYERS} suspsim_warnings EXPORT suspsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/suspsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
install(TARGETS suspsim_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET suspsim_cli_mpi)
  install(TARGETS suspsim_cli_mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(EXPORT suspsimTargets NAMESPACE suspsim:: FILE suspsimTargets.cmake
        DESTINATION ${SUSPSIM_INSTALL_CMAKEDIR})

# A static library carries its private dependencies to the consumer's link line, so the package
# config must find each of them: one find_dependency() per package the library links, derived
# from the library's link libraries (a dependency another engineer adds is picked up here).
set(suspsim_link_libraries "")
foreach(layer IN LISTS SUSPSIM_LAYERS)
  get_target_property(layer_libraries ${layer} LINK_LIBRARIES)
  list(APPEND suspsim_link_libraries ${layer_libraries})
endforeach()
set(SUSPSIM_FIND_DEPENDENCIES "")
foreach(pair IN ITEMS "fmt::=fmt" "tomlplusplus::=tomlplusplus" "nlohmann_json::=nlohmann_json"
                      "Eigen3::=Eigen3 NO_MODULE" "Boost::=Boost" "TBB::=TBB" "OpenMP::=OpenMP"
                      "Threads::=Threads" "MPI::=MPI" "hdf5::=HDF5 COMPONENTS C")
  string(REPLACE "=" ";" pair "${pair}")
  list(GET pair 0 prefix)
  list(GET pair 1 call)
  foreach(lib IN LISTS suspsim_link_libraries)
    string(FIND "${lib}" "${prefix}" at)
    if(at EQUAL 0)
      string(APPEND SUSPSIM_FIND_DEPENDENCIES "find_dependency(${call})\n")
      break()
    endif()
  endforeach()
endforeach()

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/suspsimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/suspsimConfig.cmake INSTALL_DESTINATION ${SUSPSIM_INSTALL_CMAKEDIR}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/suspsimConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/suspsimConfig.cmake
              ${PROJECT_BINARY_DIR}/suspsimConfigVersion.cmake
        DESTINATION ${SUSPSIM_INSTALL_CMAKEDIR})
