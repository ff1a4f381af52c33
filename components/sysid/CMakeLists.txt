# Vehicle parameter estimation (Sec. III-D): k = [k_wx k_wy k_wz k_T] of Eq. 18, each within 3 % after at
# most 30 s of excitation flight.
add_library(mavstack_sysid src/thrust_estimator.cpp src/rate_axis_ekf.cpp src/sysid_estimator.cpp
                           src/sysid_config.cpp src/identification.cpp)
add_library(mavstack::sysid ALIAS mavstack_sysid)
target_include_directories(mavstack_sysid PUBLIC include)
target_link_libraries(mavstack_sysid PUBLIC Eigen3::Eigen mavstack::allocation PRIVATE mavstack::config mavstack::vehicle)

# Test/tool-only excitation flight on the plant core (not part of the estimator, not for vehicles).
add_library(mavstack_sysid_excitation src/excitation.cpp)
add_library(mavstack::sysid_excitation ALIAS mavstack_sysid_excitation)
target_include_directories(mavstack_sysid_excitation PUBLIC include)
target_link_libraries(mavstack_sysid_excitation
  PUBLIC Eigen3::Eigen mavstack::sim PRIVATE mavstack::config mavstack::vehicle mavstack::allocation)

if(MAVSTACK_BUILD_TESTS)
  add_executable(sysid_test
    test/thrust_estimator_test.cpp test/rate_axis_ekf_test.cpp test/sysid_config_test.cpp)
  target_link_libraries(sysid_test PRIVATE mavstack::sysid mavstack::config mavstack::vehicle GTest::gtest_main)
  target_link_libraries(sysid_test PRIVATE mavstack::common)  # paths::data_file(): the shipped deploy/ files
  gtest_discover_tests(sysid_test)

  # Simulated excited flights: identification accuracy and tracking with the identified k.
  add_executable(sysid_flight_test test/sysid_flight_test.cpp)
  target_link_libraries(sysid_flight_test PRIVATE mavstack::sysid mavstack::sysid_excitation mavstack::sim
    mavstack::allocation mavstack::position_control mavstack::rate_control mavstack::trajectory mavstack::config
    mavstack::vehicle GTest::gtest_main)
  target_link_libraries(sysid_flight_test PRIVATE mavstack::common)
  gtest_discover_tests(sysid_flight_test DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300)
endif()

# DDS node (component "sysid") and its DDS-free conversions.
add_library(mavstack_sysid_conversions node/sysid_conversions.cpp)
target_include_directories(mavstack_sysid_conversions PUBLIC node)
target_link_libraries(mavstack_sysid_conversions PUBLIC mavstack::sysid mavstack::idl)
add_library(mavstack_sysid_node node/sysid_node.cpp)
add_library(mavstack::sysid_node ALIAS mavstack_sysid_node)
target_include_directories(mavstack_sysid_node PUBLIC node)
target_link_libraries(mavstack_sysid_node
  PUBLIC mavstack::runtime mavstack::sysid mavstack::allocation
  PRIVATE mavstack_sysid_conversions mavstack::dds mavstack::common mavstack::config)
# Component "excitation": the identification excitation flown through the stack.
add_library(mavstack_excitation_node node/excitation_node.cpp)
add_library(mavstack::excitation_node ALIAS mavstack_excitation_node)
target_include_directories(mavstack_excitation_node PUBLIC node)
target_link_libraries(mavstack_excitation_node
  PUBLIC mavstack::runtime mavstack::sysid_excitation PRIVATE mavstack::dds mavstack::common mavstack::config)
if(MAVSTACK_BUILD_TESTS)
  add_executable(sysid_conversions_test test/sysid_conversions_test.cpp)
  target_link_libraries(sysid_conversions_test PRIVATE mavstack_sysid_conversions GTest::gtest_main)
  gtest_discover_tests(sysid_conversions_test)
endif()

# Offline identification on a recording (`mav sysid FILE.mcap`, `mav report --vehicle`): MCAP and CDR in,
# OfflineIdentification out; no DDS entities.
add_library(mavstack_sysid_recording recording/recording_identification.cpp)
add_library(mavstack::sysid_recording ALIAS mavstack_sysid_recording)
target_include_directories(mavstack_sysid_recording PUBLIC recording)
target_link_libraries(mavstack_sysid_recording
  PUBLIC mavstack::sysid PRIVATE mavstack_sysid_conversions mavstack::mcap mavstack::idl mavstack::common)
if(MAVSTACK_BUILD_TESTS)
  add_executable(sysid_recording_test test/recording_identification_test.cpp)
  target_link_libraries(sysid_recording_test
    PRIVATE mavstack::sysid_recording mavstack::mcap mavstack::idl mavstack::allocation GTest::gtest_main)
  target_compile_definitions(sysid_recording_test PRIVATE MAVSTACK_SOURCE_DIR="${MAVSTACK_SOURCE_DIR}")
  gtest_discover_tests(sysid_recording_test)
endif()
