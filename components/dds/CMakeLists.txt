# The DDS runtime every node uses: one participant per process, typed writers/readers, the topic table.
add_library(mavstack_dds SHARED src/topic_catalog.cpp src/deadline_monitor.cpp src/fastdds_runtime.cpp)
add_library(mavstack::dds ALIAS mavstack_dds)
target_include_directories(mavstack_dds PUBLIC include)
target_link_libraries(mavstack_dds PUBLIC mavstack::idl PRIVATE mavstack::config mavstack::common fastrtps)

if(MAVSTACK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
