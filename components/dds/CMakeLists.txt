# The DDS runtime every node uses: one participant per process, typed writers/readers, the topic table.
# The Fast DDS code is in src/, one file per concern (its headers stay out of include/: they cost seconds
# per translation unit): participant, QoS text and reports, the in-process route, writer and reader cores,
# foreign-reader counting, reception latencies, the DDS clock.
add_library(mavstack_dds SHARED src/topic_catalog.cpp src/deadline_monitor.cpp
  src/participant.cpp src/qos_report.cpp src/local_route.cpp src/writer_core.cpp src/reader_core.cpp
  src/foreign_readers.cpp src/reception_latency.cpp src/dds_clock.cpp)
add_library(mavstack::dds ALIAS mavstack_dds)
target_include_directories(mavstack_dds PUBLIC include)
target_link_libraries(mavstack_dds PUBLIC mavstack::idl PRIVATE mavstack::config mavstack::common fastrtps)

# DDS-free tests: the topic table and its QoS, deadline monitoring, decimation (no participant, no domain).
if(MAVSTACK_BUILD_TESTS)
  add_executable(dds_test test/topic_catalog_test.cpp test/deadline_monitor_test.cpp test/stamp_decimator_test.cpp)
  target_link_libraries(dds_test PRIVATE mavstack::dds GTest::gtest_main)
  gtest_discover_tests(dds_test PROPERTIES LABELS tsan TIMEOUT 60)
endif()

if(MAVSTACK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
