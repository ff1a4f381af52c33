# A component plugin outside the mavstack tree: only the installed package is used.
cmake_minimum_required(VERSION 3.22)
project(offset_state_component CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(mavstack 0.1 REQUIRED)
add_library(offset_state MODULE offset_state.cpp)
target_compile_options(offset_state PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
# The SDK's shared libraries: the plugin uses the copy `mav` has loaded (one DDS runtime, one log).
target_link_libraries(offset_state PRIVATE mavstack::runtime mavstack::dds mavstack::idl mavstack::config Eigen3::Eigen)
