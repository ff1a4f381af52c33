# A geometry plugin outside the mavstack tree: only the installed package is used.
cmake_minimum_required(VERSION 3.22)
project(y6_coaxial_geometry CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(mavstack REQUIRED)
add_library(y6_coaxial MODULE y6_coaxial.cpp)
target_compile_options(y6_coaxial PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
# The SDK is static: keep the plugin's copy of it private, the host has its own.
target_link_options(y6_coaxial PRIVATE -Wl,--exclude-libs,ALL)
target_link_libraries(y6_coaxial PRIVATE mavstack::allocation)
