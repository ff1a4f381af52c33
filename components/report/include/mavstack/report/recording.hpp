#pragma once
// What the flight report reads from a recording, decoded into plain structs (no DDS, no MCAP): the
// loader (mcap/recording_loader.hpp) fills it, the analysis (flight_report.hpp) reads it.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace mavstack::report {
/// One recorded message's bookkeeping: stamps, sequence number and the two wall-clock times.
struct MessageMeta {
  std::uint64_t stamp_ns{0};         // header.stamp_ns (simulated or vehicle time)
  std::uint64_t seq{0};              // header.seq (per writer, from 1; 0 if the writer does not number)
  std::uint64_t log_time_ns{0};      // recorder receive time (wall clock)
  std::uint64_t publish_time_ns{0};  // DDS source timestamp (the writer's wall clock at publish)
};

/// The messages of one writer on one topic (status: one stream per component).
struct Stream {
  std::string topic;   // DDS name, e.g. "mavstack/imu"
  std::string writer;  // component_name on the status topic, empty elsewhere
  // Status: "process_name:pid". A process has one status writer for all its components, so the sequence
  // numbers of a component hosted with others have gaps that are the others' messages.
  std::string sequence_writer;
  std::vector<MessageMeta> messages;  // in file order
};

struct TruthSample {
  std::uint64_t stamp_ns{0};
  Eigen::Vector3d p_W{Eigen::Vector3d::Zero()};  // m
  Eigen::Vector3d v_W{Eigen::Vector3d::Zero()};  // m/s
  int rotor_count{0};
  std::array<double, 8> rotor_speed_rad_s{};
};

/// The position controller's reference at one tick (ControllerReference), stamped with the state's stamp.
struct ReferenceSample {
  std::uint64_t stamp_ns{0};
  Eigen::Vector3d p_ref_W{Eigen::Vector3d::Zero()};  // m
  Eigen::Vector3d v_ref_W{Eigen::Vector3d::Zero()};  // m/s
};

struct StateSample {
  std::uint64_t stamp_ns{0};
  Eigen::Vector3d p_W{Eigen::Vector3d::Zero()};      // estimated position (m)
  Eigen::Vector3d var_p_W{Eigen::Vector3d::Zero()};  // covariance_diag[0..2] (m^2)
  bool ok{false};                                    // STATE_OK set
  bool degraded{false};                              // STATE_DEGRADED set: dead reckoning
};

/// One scenario phase (FlightPhase): samples with stamp in [start_ns, end_ns) belong to it.
struct PhaseWindow {
  std::string name;
  int index{0};
  std::uint64_t start_ns{0}, end_ns{0};
};

/// The hops of the control chain, in order; each links to the previous one by the IMU sample's stamp.
enum ChainTopic { kImu, kVehicleState, kRateThrustCommand, kAngularAccelThrust, kRotorCommand, kChainTopics };

/// A chain message: the IMU stamp it derives from (imu: its own stamp) and when it was published.
struct ChainSample {
  std::uint64_t imu_stamp_ns{0};
  std::uint64_t publish_time_ns{0};
};

/// The last recorded status of one component: its level and its counters at the end of the recording.
struct ComponentStatusSample {
  std::string component, process;  // component_name, process_name
  std::uint64_t stamp_ns{0};
  int level{0};  // msg::StatusLevel
  std::string message;
  std::vector<std::pair<std::string, std::uint64_t>> counters;  // in the component's order
};

struct Recording {
  std::string file;
  std::uint64_t messages{0};               // read from the file
  std::string damage_warning;              // what a damaged or truncated file lost; "" if it read whole
  std::uint64_t undecodable{0};            // on a known topic but not decodable as its schema
  std::vector<Stream> streams;             // every topic (and status writer) seen, in first-seen order
  std::vector<TruthSample> truth;          // sorted by stamp
  std::vector<ReferenceSample> reference;  // sorted by stamp
  std::vector<StateSample> state;          // sorted by stamp
  std::vector<PhaseWindow> phases;         // sorted by start, one per index
  std::array<std::vector<ChainSample>, kChainTopics> chain;  // in file order
  std::vector<ComponentStatusSample> final_status;           // one per component, in first-seen order
};
}  // namespace mavstack::report
