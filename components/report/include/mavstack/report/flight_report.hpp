#pragma once
// The flight report: tracking and estimation errors per phase, estimator consistency, topic rates and
// losses, control-chain latency and rotor speeds, computed from a recording alone.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mavstack/common/error_stats.hpp"
#include "mavstack/report/recording.hpp"

namespace mavstack::report {
/// The error statistics `mav fly` prints too (one implementation, components/common).
using ErrorStats = mavstack::ErrorStats;

struct PhaseReport {
  std::string name;
  std::uint64_t start_ns{0}, end_ns{0};
  std::uint64_t truth_samples{0};  // ground truth samples in the window
  double expected_samples{0.0};    // window length times the ground truth's nominal rate
  ErrorStats tracking;             // truth - controller reference, at equal stamps
  ErrorStats estimate;             // estimate - truth, at equal stamps, STATE_OK samples only
};

/// Fraction of STATE_OK samples whose estimate lies within 3 sigma of the truth.
/// A stretch of dead reckoning (STATE_DEGRADED on consecutive states, e.g. a pose dropout).
struct DegradedInterval {
  std::uint64_t from_ns{0}, to_ns{0};  // first and last degraded state
  double error_at_end_m{0.0};          // |estimate - truth| at the last degraded state
  double jump_after_m{0.0};  // largest change of the estimate error between consecutive states in the 1 s after
};

struct EstimatorReport {
  std::uint64_t samples{0};
  Eigen::Vector3d within_3sigma{Eigen::Vector3d::Zero()};  // per axis, in [0, 1]
  double within_3sigma_all{0.0};                           // all three axes at once
  std::vector<DegradedInterval> degraded;
};

struct TopicReport {
  std::string topic, writer;
  std::uint64_t count{0};
  std::uint64_t first_stamp_ns{0}, last_stamp_ns{0};
  double rate_hz{0.0};       // (count - 1) / (last - first stamp), simulated time; 0 below 2 samples
  double nominal_hz{0.0};    // from the topic table; 0: event topic or unknown
  double rate_ratio{0.0};    // rate_hz / nominal_hz; 0 without a nominal rate
  double wall_rate_hz{0.0};  // the same over the recorder's receive times
  bool numbered{false};      // the writer sets header.seq
  std::uint64_t first_seq{0}, last_seq{0};
  std::uint64_t missing_before_first{0};  // first_seq - 1: the recording began late
  std::uint64_t seq_gaps{0};              // jumps in the sorted, distinct sequence numbers
  std::uint64_t lost_in_gaps{0};          // numbers missing inside those jumps
  std::uint64_t duplicates{0};            // repeated sequence numbers
  std::uint64_t writer_restarts{0};       // the numbers started again (a respawned writer): fell by over 64
  // Periodic topics: [last stamp before, first stamp after] each silence longer than 10 periods and 50 ms.
  std::vector<std::pair<std::uint64_t, std::uint64_t>> outages;
};

/// One hop of the control chain (or end to end): publish time of the later message minus that of the
/// earlier one, over the IMU stamps present in both (microseconds, wall clock); nearest-rank percentiles.
struct LatencyReport {
  std::string hop;  // e.g. "imu->vehicle_state", "end_to_end"
  std::uint64_t count{0};
  double p50_us{0.0}, p99_us{0.0}, max_us{0.0};
};

struct RotorReport {
  int rotor{0};  // 1-based
  double min_rad_s{0.0}, max_rad_s{0.0};
};

/// A component's counters in its last recorded status. `rejections`: those that count rejected or dropped
/// input (mavstack::is_rejection_counter) and are not 0.
struct ComponentReport {
  std::string component, process;
  int level{0};
  std::string message;
  std::vector<std::pair<std::string, std::uint64_t>> counters;
  std::vector<std::pair<std::string, std::uint64_t>> rejections;
};

struct FlightReport {
  std::string file;
  std::uint64_t messages{0}, undecodable{0};
  std::vector<PhaseReport> phases;
  PhaseReport overall;  // every sample inside some phase window
  EstimatorReport estimator;
  std::vector<TopicReport> topics;
  std::vector<LatencyReport> latency;
  std::vector<RotorReport> rotors;  // true rotor speeds (ground truth)
  std::vector<ComponentReport> components;  // final status counters, in first-seen order
  std::vector<std::string> warnings;
};

/// Nominal rates by DDS topic name (Hz), from the topic table; status is per writer.
using NominalRates = std::map<std::string, double>;

/// The report of `recording`. Without phase windows the whole recording is one phase named "all";
/// without controller references the tracking statistics stay empty. Both add a warning.
FlightReport analyze(const Recording& recording, const NominalRates& nominal_hz);

/// Hop names in chain order, then "end_to_end".
const std::vector<std::string>& latency_hops();
}  // namespace mavstack::report
