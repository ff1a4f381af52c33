# libFuzzer harnesses (MAVSTACK_FUZZ=ON): one per input the stack reads from outside. ctest fuzz.<target>
# replays the committed regression inputs (regressions/<target>/), then fuzzes for MAVSTACK_FUZZ_SECONDS from
# seeds that fuzz_seeds assembles from the repository's own files into the build tree (never committed).
# scripts/fuzz.sh runs them longer, keeping the corpora.
set(fuzz_targets fuzz_config fuzz_mcap fuzz_cdr fuzz_trajectory fuzz_allocator)
foreach(t ${fuzz_targets})
  add_executable(${t} ${t}.cpp)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${t} PRIVATE MAVSTACK_FUZZ_DEPLOY_DIR="${MAVSTACK_SOURCE_DIR}/deploy")
endforeach()
target_link_libraries(fuzz_config PRIVATE mavstack::builtin mavstack::runtime mavstack::scenario mavstack::allocation
                                          mavstack::vehicle mavstack::trajectory mavstack::sim mavstack::rate_control
                                          mavstack::position_control mavstack::estimation mavstack::sysid
                                          mavstack::sysid_excitation mavstack::config mavstack::common)
target_link_libraries(fuzz_mcap PRIVATE mavstack::mcap mavstack::report_loader mavstack::report mavstack::dds)
target_link_libraries(fuzz_cdr PRIVATE mavstack::idl)
target_link_libraries(fuzz_trajectory PRIVATE mavstack::trajectory)
target_link_libraries(fuzz_allocator PRIVATE mavstack::allocation mavstack::vehicle mavstack::config)

# Seeds: configs of deploy/ and tests/, requests of deploy/trajectories, the shipped vehicles, a recording of
# every topic type (MCAP, all three compressions) and its samples (CDR).
add_executable(fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(fuzz_seeds PRIVATE mavstack::builtin mavstack::trajectory mavstack::allocation mavstack::mcap
                                         mavstack::dds mavstack::idl mavstack::config mavstack_test_support)
set(fuzz_dir ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME fuzz.seeds COMMAND fuzz_seeds ${MAVSTACK_SOURCE_DIR} ${fuzz_dir}/seeds)
set_tests_properties(fuzz.seeds PROPERTIES FIXTURES_SETUP fuzz_seeds LABELS fuzz)
foreach(t ${fuzz_targets})
  add_test(NAME fuzz.${t}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:${t}> ${MAVSTACK_FUZZ_SECONDS} ${fuzz_dir}/work/${t}
            ${fuzz_dir}/seeds/${t} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t} --fresh)
  math(EXPR fuzz_timeout "${MAVSTACK_FUZZ_SECONDS} + 180")
  set_tests_properties(fuzz.${t} PROPERTIES FIXTURES_REQUIRED fuzz_seeds LABELS fuzz TIMEOUT ${fuzz_timeout})
endforeach()
