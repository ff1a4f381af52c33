# A geometry plugin outside the mavstack tree: only the installed package is used.
cmake_minimum_required(VERSION 3.22)
project(y6_coaxial_geometry CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(mavstack 0.1 REQUIRED)
add_library(y6_coaxial MODULE y6_coaxial.cpp)
target_compile_options(y6_coaxial PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
# The SDK's shared libraries: the plugin uses the copy its host (mav, the plant, the allocator) has loaded.
target_link_libraries(y6_coaxial PRIVATE mavstack::allocation)
