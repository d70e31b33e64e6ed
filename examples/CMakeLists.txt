# Examples, built with the project and run by ctest (tests/c_api, tests/python).
add_subdirectory(c)
add_subdirectory(plugin)
