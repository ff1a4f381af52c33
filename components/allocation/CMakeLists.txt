# components/allocation/CMakeLists.txt: control allocation (Eq. 15-18), rotor layouts as plugins.
add_library(mavstack_allocation SHARED
  src/geometry.cpp src/geometry_registry.cpp src/allocator.cpp src/bounded_lp.cpp
  src/allocation_setup.cpp
  geometries/hexa_x.cpp geometries/hexa_plus.cpp geometries/quad_x.cpp geometries/quad_plus.cpp
  geometries/octo_x.cpp geometries/generic.cpp)
add_library(mavstack::allocation ALIAS mavstack_allocation)
target_include_directories(mavstack_allocation
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# config and vehicle are public: a geometry factory (plugin) reads GeometryParams through them.
target_link_libraries(mavstack_allocation
  PUBLIC Eigen3::Eigen mavstack::config mavstack::vehicle PRIVATE mavstack::common ${CMAKE_DL_LIBS})

if(MAVSTACK_BUILD_TESTS)
  # Plugins that must be refused: one built for another ABI version, one without the entry point.
  add_library(allocation_test_bad_abi_plugin MODULE test/bad_abi_plugin.cpp)
  target_link_libraries(allocation_test_bad_abi_plugin PRIVATE mavstack::allocation)
  add_library(allocation_test_no_symbol_plugin MODULE test/no_symbol_plugin.cpp)
  add_library(allocation_test_plugin MODULE test/test_plugin.cpp)
  target_link_libraries(allocation_test_plugin PRIVATE mavstack::allocation)

  add_executable(allocation_test
    test/geometry_test.cpp test/allocator_test.cpp test/geometry_registry_test.cpp
    test/bounded_lp_test.cpp)
  target_include_directories(allocation_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(allocation_test PRIVATE mavstack::allocation mavstack::common GTest::gtest_main)
  target_compile_definitions(allocation_test PRIVATE
    BAD_ABI_PLUGIN="$<TARGET_FILE:allocation_test_bad_abi_plugin>"
    NO_SYMBOL_PLUGIN="$<TARGET_FILE:allocation_test_no_symbol_plugin>"
    TEST_PLUGIN="$<TARGET_FILE:allocation_test_plugin>")
  add_dependencies(allocation_test allocation_test_bad_abi_plugin allocation_test_no_symbol_plugin
                   allocation_test_plugin)
  gtest_discover_tests(allocation_test)
endif()

if(MAVSTACK_BUILD_BENCHMARKS)
  add_executable(allocation_bench bench/allocation_bench.cpp)
  target_include_directories(allocation_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(allocation_bench PRIVATE mavstack::allocation mavstack::common benchmark::benchmark)
  # Fixed number of calls per case, for instruction counts under valgrind --tool=callgrind.
  add_executable(allocation_callgrind_driver bench/allocation_callgrind_driver.cpp)
  target_include_directories(allocation_callgrind_driver PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(allocation_callgrind_driver PRIVATE mavstack::allocation mavstack::common)
endif()

# DDS node (component "allocator") and its DDS-free conversions.
add_library(mavstack_allocation_conversions node/allocation_conversions.cpp)
target_include_directories(mavstack_allocation_conversions PUBLIC node)
target_link_libraries(mavstack_allocation_conversions PUBLIC mavstack::allocation mavstack::idl)
add_library(mavstack_allocation_node node/allocation_node.cpp)
add_library(mavstack::allocation_node ALIAS mavstack_allocation_node)
target_include_directories(mavstack_allocation_node PUBLIC node)
target_link_libraries(mavstack_allocation_node
  PUBLIC mavstack::runtime mavstack::allocation PRIVATE mavstack_allocation_conversions mavstack::dds mavstack::common)
if(MAVSTACK_BUILD_TESTS)
  add_executable(allocation_conversions_test test/allocation_conversions_test.cpp)
  target_link_libraries(allocation_conversions_test PRIVATE mavstack_allocation_conversions GTest::gtest_main)
  gtest_discover_tests(allocation_conversions_test)
endif()
