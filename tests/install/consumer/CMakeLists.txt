# Consumers of the installed package: the C++ one links suspsim::suspsim (everything), the C one
# suspsim::core alone (the controller interface of an ECU: no TOML, JSON or threads).
cmake_minimum_required(VERSION 3.25)
project(suspsim_consumer LANGUAGES CXX C)
find_package(suspsim 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE suspsim::suspsim)
add_executable(consumer_c main.c)
set_target_properties(consumer_c PROPERTIES LINKER_LANGUAGE CXX)
target_link_libraries(consumer_c PRIVATE suspsim::core m)
