# Flight report (`mav report`): analysis of a recording alone (pure core) and its MCAP loader.
add_library(mavstack_report src/flight_report.cpp src/report_output.cpp src/report_plots.cpp)
add_library(mavstack::report ALIAS mavstack_report)
target_include_directories(mavstack_report PUBLIC include)
target_link_libraries(mavstack_report PUBLIC Eigen3::Eigen mavstack::common)

# MCAP -> Recording: decodes the recorded CDR with the generated types.
add_library(mavstack_report_loader mcap/recording_loader.cpp)
add_library(mavstack::report_loader ALIAS mavstack_report_loader)
target_include_directories(mavstack_report_loader PUBLIC mcap)
target_link_libraries(mavstack_report_loader PUBLIC mavstack::report PRIVATE mavstack::mcap mavstack::idl mavstack::common)

if(MAVSTACK_BUILD_TESTS)
  add_executable(report_test test/report_test.cpp)
  target_link_libraries(report_test PRIVATE mavstack::report_loader mavstack::report mavstack::mcap mavstack::idl
                                            mavstack::common GTest::gtest_main)
  gtest_discover_tests(report_test TEST_PREFIX "report.")
endif()
