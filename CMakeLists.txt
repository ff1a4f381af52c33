cmake_minimum_required(VERSION 3.22)
project(mavstack VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(MAVSTACK_WERROR "Treat warnings as errors (on in CI)" OFF)
option(MAVSTACK_BUILD_TESTS "Build the tests" ON)
option(MAVSTACK_BUILD_BENCHMARKS "Build the benchmarks" ON)
# libFuzzer harnesses (tests/fuzz, ctest -L fuzz): all of our code coverage-instrumented. Clang only; combine
# with sanitizers through CMAKE_CXX_FLAGS or MAVSTACK_SANITIZE (docs/ROBUSTNESS.md, "Fuzzing").
option(MAVSTACK_FUZZ "Build the libFuzzer harnesses (clang only)" OFF)
set(MAVSTACK_FUZZ_SECONDS 60 CACHE STRING "Fuzzing time of each ctest fuzz.<target> (s)")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Our own code only: generated Fast DDS sources get their own (relaxed) flags in idl/.
set(MAVSTACK_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)
if(MAVSTACK_WERROR)
  list(APPEND MAVSTACK_WARNINGS -Werror)
endif()
add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:${MAVSTACK_WARNINGS}>")
include(cmake/sanitizers.cmake)

if(MAVSTACK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MAVSTACK_FUZZ=ON needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID} "
                        "${CMAKE_CXX_COMPILER_VERSION}: configure a new build folder with "
                        "CC=clang-14 CXX=clang++-14 (Debian: clang-14 libfuzzer-14-dev, scripts/install-deps.sh)")
  endif()
  if(NOT MAVSTACK_BUILD_TESTS)
    message(FATAL_ERROR "MAVSTACK_FUZZ=ON needs MAVSTACK_BUILD_TESTS=ON (the harnesses are tests)")
  endif()
  # Coverage feedback in every object of ours, generated code included; the harnesses add the libFuzzer
  # runtime when they link (-fsanitize=fuzzer, tests/fuzz). Nothing else links a runtime for it.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(Threads REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)
find_program(CYCLONE_IDLC idlc)
find_package(Python3 COMPONENTS Interpreter)
if(MAVSTACK_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()
if(MAVSTACK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# The source tree, for tests and benchmarks only: the product finds its data at run time (mavstack::paths).
set(MAVSTACK_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# The build tree has the install layout: bin/mav, lib/ with the SDK's shared libraries, share/mavstack (a
# link to deploy/). mavstack::paths::data_dir() goes from the library's (or the executable's) folder to
# share/mavstack by the same relative path in both, so nothing absolute is compiled in.
include(GNUInstallDirs)
file(RELATIVE_PATH MAVSTACK_LIBDIR_TO_DATADIR ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_FULL_DATADIR}/mavstack)
file(RELATIVE_PATH MAVSTACK_BINDIR_TO_DATADIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/mavstack)
file(RELATIVE_PATH MAVSTACK_BINDIR_TO_LIBDIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
file(RELATIVE_PATH mavstack_rel_libdir ${CMAKE_INSTALL_PREFIX} ${CMAKE_INSTALL_FULL_LIBDIR})
file(RELATIVE_PATH mavstack_rel_bindir ${CMAKE_INSTALL_PREFIX} ${CMAKE_INSTALL_FULL_BINDIR})
file(RELATIVE_PATH mavstack_rel_datadir ${CMAKE_INSTALL_PREFIX} ${CMAKE_INSTALL_FULL_DATADIR})
set(MAVSTACK_BUILD_LIBDIR ${CMAKE_BINARY_DIR}/${mavstack_rel_libdir})
set(MAVSTACK_BUILD_BINDIR ${CMAKE_BINARY_DIR}/${mavstack_rel_bindir})
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/${mavstack_rel_datadir})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/deploy ${CMAKE_BINARY_DIR}/${mavstack_rel_datadir}/mavstack SYMBOLIC)

add_subdirectory(idl)
add_subdirectory(components)
add_subdirectory(sim)
add_subdirectory(tools)
if(MAVSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
include(cmake/install.cmake)
