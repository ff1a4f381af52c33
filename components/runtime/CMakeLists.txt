# Component base, registry (with component plugins), the process host (composition), the lockstep protocol
# and the supervisor of a deployment's processes.
add_library(mavstack_runtime SHARED src/registry.cpp src/process.cpp src/deployment.cpp src/lockstep.cpp
  src/supervisor.cpp)
add_library(mavstack::runtime ALIAS mavstack_runtime)
target_include_directories(mavstack_runtime PUBLIC include)
target_link_libraries(mavstack_runtime PUBLIC mavstack::dds mavstack::config mavstack::common PRIVATE ${CMAKE_DL_LIBS})

if(MAVSTACK_BUILD_TESTS)
  # Component plugins: one that loads, one built for another ABI version, one without the entry point,
  # one whose registration throws.
  add_library(runtime_test_probe_plugin MODULE test/probe_plugin.cpp)
  target_link_libraries(runtime_test_probe_plugin PRIVATE mavstack::runtime)
  add_library(runtime_test_bad_abi_plugin MODULE test/bad_abi_component_plugin.cpp)
  target_link_libraries(runtime_test_bad_abi_plugin PRIVATE mavstack::runtime)
  add_library(runtime_test_no_entry_point_plugin MODULE test/no_entry_point_plugin.cpp)
  add_library(runtime_test_twice_plugin MODULE test/twice_plugin.cpp)
  target_link_libraries(runtime_test_twice_plugin PRIVATE mavstack::runtime)

  # Without DDS (no domain): process files and overrides, component plugins, the lockstep protocol's
  # settings and schedule.
  add_executable(runtime_test test/process_spec_test.cpp test/component_registry_test.cpp test/lockstep_test.cpp)
  target_link_libraries(runtime_test PRIVATE mavstack::runtime mavstack::config mavstack::config_test_support
                                             GTest::gmock GTest::gtest_main)
  target_compile_definitions(runtime_test PRIVATE
    PROBE_PLUGIN_DIR="$<TARGET_FILE_DIR:runtime_test_probe_plugin>"
    PROBE_PLUGIN_NAME="$<TARGET_FILE_NAME:runtime_test_probe_plugin>"
    BAD_ABI_PLUGIN="$<TARGET_FILE:runtime_test_bad_abi_plugin>"
    NO_ENTRY_POINT_PLUGIN="$<TARGET_FILE:runtime_test_no_entry_point_plugin>"
    TWICE_PLUGIN="$<TARGET_FILE:runtime_test_twice_plugin>")
  add_dependencies(runtime_test runtime_test_probe_plugin runtime_test_bad_abi_plugin
                   runtime_test_no_entry_point_plugin runtime_test_twice_plugin)
  gtest_discover_tests(runtime_test PROPERTIES LABELS tsan)
  # Child processes only (/bin/sh, /bin/sleep): no DDS.
  add_executable(supervisor_test test/supervisor_test.cpp)
  target_link_libraries(supervisor_test PRIVATE mavstack::runtime GTest::gtest_main)
  gtest_discover_tests(supervisor_test PROPERTIES LABELS tsan TIMEOUT 60)
endif()
