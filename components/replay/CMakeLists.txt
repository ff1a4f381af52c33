# Replay (`mav replay`): the pure schedule and pacing of recorded messages; the DDS side lives in tools/mav.
add_library(mavstack_replay src/replay_schedule.cpp src/replay_pacer.cpp)
add_library(mavstack::replay ALIAS mavstack_replay)
target_include_directories(mavstack_replay PUBLIC include)

if(MAVSTACK_BUILD_TESTS)
  add_executable(replay_test test/replay_schedule_test.cpp test/replay_pacer_test.cpp)
  target_link_libraries(replay_test PRIVATE mavstack::replay GTest::gtest_main)
  gtest_discover_tests(replay_test TEST_PREFIX "replay.")
endif()
