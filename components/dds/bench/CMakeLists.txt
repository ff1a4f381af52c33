# hop_latency_bench: a two-process program, not a Google Benchmark (it measures DDS delivery, not a loop).
add_executable(hop_latency_bench hop_latency_bench.cpp bare_fastdds_hop.cpp)
target_link_libraries(hop_latency_bench PRIVATE mavstack::dds mavstack::idl mavstack::common fastrtps fastcdr)
set_target_properties(hop_latency_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

if(MAVSTACK_BUILD_TESTS)
  # Checks that data flows through both implementations (exit status), never the timing.
  add_test(NAME hop_latency_bench_smoke COMMAND hop_latency_bench --count 200 --rounds 1 --domain-base 140)
  set_tests_properties(hop_latency_bench_smoke PROPERTIES TIMEOUT 120 LABELS "dds;bench")
  add_test(NAME hop_latency_bench_ring_smoke COMMAND hop_latency_bench --chain 3 --count 200 --domain-base 139)
  set_tests_properties(hop_latency_bench_ring_smoke PROPERTIES TIMEOUT 120 LABELS "dds;bench")
endif()
