// The flight report on synthetic recordings written with McapWriter, where the answer is known by
// construction: tracking and estimation errors per phase, phase boundaries, sequence gaps, rates,
// latency percentiles, estimator consistency, truncated files.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "mavstack/msg/control.h"
#include "mavstack/msg/sensors.h"
#include "mavstack/msg/state.h"
#include "mavstack/msg/status.h"
#include "mavstack/msg/trajectory.h"
#include "mavstack/msg/type_table.hpp"
#include "mavstack/recorder/mcap_writer.hpp"
#include "mavstack/report/flight_report.hpp"
#include "mavstack/report/report_output.hpp"
#include "recording_loader.hpp"

namespace mavstack::report {
namespace {
constexpr std::uint64_t kMs = 1'000'000;  // ns
constexpr std::uint64_t kSecond = 1000 * kMs;
constexpr double kTol = 1e-12;
constexpr double kOffsetX = 0.03;     // phase 1: constant truth - reference offset in x (m)
constexpr double kAmplitudeY = 0.05;  // phase 2: y error kAmplitudeY cos(2 pi k / kPeriod) (m)
constexpr int kPeriod = 100;          // samples per period of the phase 2 error
constexpr double kEstimateZ = 0.01;   // estimate - truth in z everywhere (m)

const NominalRates kNominal = {{"mavstack/ground_truth", 1000.0}, {"mavstack/imu", 1000.0}, {"mavstack/status", 2.0}};

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("report_test_" + name)).string();
}

msg::StampHeader header(std::uint64_t stamp, std::uint64_t sample_stamp, std::uint64_t seq) {
  msg::StampHeader h;
  h.stamp_ns(stamp);
  h.sample_stamp_ns(sample_stamp);
  h.seq(seq);
  return h;
}

// A recording written message by message; one channel per topic.
class SyntheticRecording {
 public:
  explicit SyntheticRecording(const std::string& path, recorder::McapWriterOptions options = {})
      : path_(path), mcap_(path, options) {}

  template <class T>
  void write(const std::string& topic, const T& sample, std::uint64_t log_ns, std::uint64_t publish_ns) {
    const msg::TypeEntry& type = msg::type_entry<T>();
    auto it = channels_.find(topic);
    if (it == channels_.end()) {
      const std::uint16_t schema = mcap_.add_schema(type.name, "omgidl", "");
      it = channels_.emplace(topic, mcap_.add_channel(schema, topic, "cdr")).first;
    }
    const std::vector<std::uint8_t> cdr = msg::serialize_cdr(type, &sample);
    ASSERT_FALSE(cdr.empty());
    mcap_.write_message(it->second, log_ns, publish_ns, cdr.data(), cdr.size());
  }
  template <class T>
  void write(const std::string& topic, const T& sample) {
    write(topic, sample, sample.header().stamp_ns(), sample.header().stamp_ns());
  }
  void phase(int index, const std::string& name, std::uint64_t start_ns, std::uint64_t end_ns) {
    msg::FlightPhase f;
    f.header(header(start_ns, start_ns, static_cast<std::uint64_t>(index) + 1));
    f.scenario("synthetic");
    f.index(static_cast<std::uint16_t>(index));
    f.name(name);
    f.start_ns(start_ns);
    f.end_ns(end_ns);
    write("mavstack/flight_phase", f);
  }
  void truth(std::uint64_t stamp, std::uint64_t seq, const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W) {
    msg::GroundTruth g;
    g.header(header(stamp, stamp, seq));
    g.p_W({p_W.x(), p_W.y(), p_W.z()});
    g.v_W({v_W.x(), v_W.y(), v_W.z()});
    g.rotor_count(4);
    const double w = 500.0 + static_cast<double>(seq % 7);  // rotor i: 500 + i + seq % 7 (rad/s)
    g.rotor_speed_rad_s({w, w + 1.0, w + 2.0, w + 3.0, 0.0, 0.0, 0.0, 0.0});
    write("mavstack/ground_truth", g);
  }
  void reference(std::uint64_t stamp, std::uint64_t seq, const Eigen::Vector3d& p_ref_W) {
    msg::ControllerReference c;
    c.header(header(stamp, stamp, seq));
    c.p_ref_W({p_ref_W.x(), p_ref_W.y(), p_ref_W.z()});
    write("mavstack/controller_reference", c);
  }
  void state(std::uint64_t stamp, std::uint64_t seq, const Eigen::Vector3d& p_W, double variance, bool ok) {
    msg::VehicleState v;
    v.header(header(stamp, stamp, seq));
    v.p_W({p_W.x(), p_W.y(), p_W.z()});
    std::array<double, 15> cov{};
    cov.fill(variance);
    v.covariance_diag(cov);
    v.status_flags(ok ? msg::STATE_OK : msg::STATE_INITIALIZING);
    write("mavstack/vehicle_state", v);
  }
  Recording load() {
    mcap_.close();
    return load_recording(path_);
  }
  recorder::McapWriter& mcap() { return mcap_; }

 private:
  std::string path_;
  recorder::McapWriter mcap_;
  std::map<std::string, std::uint16_t> channels_;
};

Eigen::Vector3d reference_at(std::uint64_t stamp) {
  const double t = static_cast<double>(stamp) * 1e-9;
  return {t, 0.5 * t, 1.0 + 0.1 * t};
}

// Phase 1 [1 s, 2 s): constant x offset; phase 2 [2 s, 3 s): y error kAmplitudeY cos(2 pi k / kPeriod),
// k counted from the phase start, so the sample at exactly 2 s carries the full y error. Samples before
// and after the phases have a 1 m error the report must not count.
void write_two_phase_flight(SyntheticRecording* rec) {
  rec->phase(0, "offset", 1 * kSecond, 2 * kSecond);
  rec->phase(1, "sinusoid", 2 * kSecond, 3 * kSecond);
  std::uint64_t seq = 0;
  for (std::uint64_t stamp = kSecond / 2; stamp <= 3 * kSecond + kSecond / 2; stamp += kMs) {
    ++seq;
    Eigen::Vector3d e(1.0, 1.0, 1.0);
    if (stamp >= kSecond && stamp < 2 * kSecond) {
      e = Eigen::Vector3d(kOffsetX, 0.0, 0.0);
    } else if (stamp >= 2 * kSecond && stamp < 3 * kSecond) {
      const double k = static_cast<double>((stamp - 2 * kSecond) / kMs);
      e = Eigen::Vector3d(0.0, kAmplitudeY * std::cos(2.0 * M_PI * k / kPeriod), 0.0);
    }
    const Eigen::Vector3d p_ref = reference_at(stamp);
    rec->reference(stamp, seq, p_ref);
    rec->truth(stamp, seq, p_ref + e, Eigen::Vector3d::Zero());
    rec->state(stamp, seq, p_ref + e + Eigen::Vector3d(0.0, 0.0, kEstimateZ), 1.0, true);
  }
}

// Per phase, RMS and max equal the injected error pattern: constant offset, then a cosine over whole
// periods (mean of cos^2 = 1/2, so RMS = A / sqrt 2, max = A at k = 0).
TEST(FlightReport, PhaseTrackingErrorsEqualTheInjectedPattern) {
  SyntheticRecording rec(temp_path("two_phase.mcap"));
  write_two_phase_flight(&rec);
  const FlightReport r = analyze(rec.load(), kNominal);
  ASSERT_EQ(r.phases.size(), 2u);
  const PhaseReport& offset = r.phases[0];
  const PhaseReport& sinusoid = r.phases[1];
  EXPECT_EQ(offset.name, "offset");
  EXPECT_EQ(offset.tracking.samples, 1000u);
  EXPECT_EQ(offset.truth_samples, 1000u);
  EXPECT_NEAR(offset.expected_samples, 1000.0, kTol);
  EXPECT_NEAR(offset.tracking.rms_m(), kOffsetX, kTol);
  EXPECT_NEAR(offset.tracking.max_m, kOffsetX, kTol);
  EXPECT_NEAR(offset.tracking.rms_axis_m().x(), kOffsetX, kTol);
  EXPECT_NEAR(offset.tracking.rms_axis_m().y(), 0.0, kTol);
  EXPECT_NEAR(offset.tracking.max_axis_m.y(), 0.0, kTol);  // the y peak at exactly 2 s is not in phase 1
  EXPECT_NEAR(offset.tracking.duration_s(), 0.999, kTol);

  EXPECT_EQ(sinusoid.tracking.samples, 1000u);
  EXPECT_NEAR(sinusoid.tracking.rms_m(), kAmplitudeY / std::sqrt(2.0), kTol);
  EXPECT_NEAR(sinusoid.tracking.rms_axis_m().y(), kAmplitudeY / std::sqrt(2.0), kTol);
  EXPECT_NEAR(sinusoid.tracking.max_m, kAmplitudeY, kTol);
  EXPECT_NEAR(sinusoid.tracking.max_axis_m.y(), kAmplitudeY, kTol);
  EXPECT_NEAR(sinusoid.tracking.max_axis_m.x(), 0.0, kTol);

  // Overall: the 2000 samples of both phases, none of the 1 m errors outside them.
  EXPECT_EQ(r.overall.tracking.samples, 2000u);
  EXPECT_NEAR(r.overall.tracking.rms_m(), std::sqrt((kOffsetX * kOffsetX + kAmplitudeY * kAmplitudeY / 2.0) / 2.0),
              kTol);
  EXPECT_NEAR(r.overall.tracking.max_m, kAmplitudeY, kTol);

  for (const PhaseReport* p : {&offset, &sinusoid, &r.overall}) {
    EXPECT_NEAR(p->estimate.rms_axis_m().z(), kEstimateZ, kTol) << p->name;
    EXPECT_NEAR(p->estimate.max_axis_m.z(), kEstimateZ, kTol) << p->name;
    EXPECT_NEAR(p->estimate.rms_axis_m().x(), 0.0, kTol) << p->name;
  }
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
}

// Truth samples without a reference at the same stamp count as recorded but not as tracked.
TEST(FlightReport, TruthWithoutReferenceIsNotTracked) {
  SyntheticRecording rec(temp_path("missing_reference.mcap"));
  rec.phase(0, "hover", 0, 100 * kMs);
  for (std::uint64_t k = 0; k < 100; ++k) {
    const Eigen::Vector3d p(0.0, 0.0, 1.0);
    if (k % 4 != 0) rec.reference(k * kMs, k + 1, p);
    rec.truth(k * kMs, k + 1, p + Eigen::Vector3d(0.0, 0.0, k % 4 == 0 ? 1.0 : 0.02), Eigen::Vector3d::Zero());
  }
  const FlightReport r = analyze(rec.load(), kNominal);
  ASSERT_EQ(r.phases.size(), 1u);
  EXPECT_EQ(r.phases[0].truth_samples, 100u);
  EXPECT_EQ(r.phases[0].tracking.samples, 75u);
  EXPECT_NEAR(r.phases[0].tracking.rms_m(), 0.02, kTol);
}

// A recording without phases is one phase "all" over the truth; without references, no tracking.
TEST(FlightReport, NoPhasesNoReferenceGiveOnePhaseAndWarnings) {
  SyntheticRecording rec(temp_path("bare.mcap"));
  for (std::uint64_t k = 0; k < 50; ++k)
    rec.truth(5 * kSecond + k * kMs, k + 1, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const FlightReport r = analyze(rec.load(), kNominal);
  ASSERT_EQ(r.phases.size(), 1u);
  EXPECT_EQ(r.phases[0].name, "all");
  EXPECT_EQ(r.phases[0].start_ns, 5 * kSecond);
  EXPECT_EQ(r.phases[0].end_ns, 5 * kSecond + 49 * kMs + 1);
  EXPECT_EQ(r.phases[0].truth_samples, 50u);
  EXPECT_EQ(r.phases[0].tracking.samples, 0u);
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_NE(r.warnings[0].find("flight_phase"), std::string::npos);
  EXPECT_NE(r.warnings[1].find("controller_reference"), std::string::npos);
  ASSERT_EQ(r.rotors.size(), 4u);
  EXPECT_DOUBLE_EQ(r.rotors[2].min_rad_s, 502.0);  // 500 + rotor index + seq % 7, seq 1..50
  EXPECT_DOUBLE_EQ(r.rotors[2].max_rad_s, 508.0);
}

// A lost flight_phase message (a hole in the indices) is a warning naming the index; its samples count
// for no phase.
TEST(FlightReport, LostPhaseMessageIsAWarning) {
  SyntheticRecording rec(temp_path("lost_phase.mcap"));
  rec.phase(0, "takeoff", 0, 10 * kMs);
  rec.phase(2, "land", 20 * kMs, 30 * kMs);
  for (std::uint64_t k = 0; k < 30; ++k) {
    rec.reference(k * kMs, k + 1, Eigen::Vector3d::Zero());
    rec.truth(k * kMs, k + 1, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  }
  const FlightReport r = analyze(rec.load(), kNominal);
  ASSERT_EQ(r.phases.size(), 2u);
  EXPECT_EQ(r.overall.tracking.samples, 20u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("phase indices 1"), std::string::npos) << r.warnings[0];
}

// The input checks of each component reach the report: its last status's counters, with the nonzero
// counters of rejected or dropped input listed (and warned about); earlier statuses do not count.
TEST(FlightReport, FinalStatusCountersListRejections) {
  SyntheticRecording rec(temp_path("status_counters.mcap"));
  const auto status = [&](const char* component, std::uint64_t k,
                          const std::vector<std::pair<std::string, std::uint64_t>>& counters) {
    msg::ComponentStatus s;
    s.header(header(k * 500 * kMs, k * 500 * kMs, k));
    s.component_name(component);
    s.process_name("stack");
    s.pid(7);
    for (const auto& [name, value] : counters) {
      msg::StatusCounter c;
      c.name(name);
      c.value(value);
      s.counters().push_back(c);
    }
    rec.write("mavstack/status", s);
  };
  status("estimator", 1, {{"imu_samples", 500}, {"imu_future", 0}, {"poses_dropped", 0}});
  status("allocator", 1, {{"allocations", 500}, {"angular_accel_thrust_non_finite", 0}});
  status("estimator", 2, {{"imu_samples", 1000}, {"imu_future", 1}, {"imu_restarts", 2}, {"poses_dropped", 3}});
  const FlightReport r = analyze(rec.load(), kNominal);
  ASSERT_EQ(r.components.size(), 2u);
  const ComponentReport& estimator = r.components[0];
  EXPECT_EQ(estimator.component, "estimator");
  ASSERT_EQ(estimator.counters.size(), 4u);
  EXPECT_EQ(estimator.counters[0], (std::pair<std::string, std::uint64_t>{"imu_samples", 1000}));
  ASSERT_EQ(estimator.rejections.size(), 2u);  // imu_restarts counts writers, not rejections
  EXPECT_EQ(estimator.rejections[0], (std::pair<std::string, std::uint64_t>{"imu_future", 1}));
  EXPECT_EQ(estimator.rejections[1], (std::pair<std::string, std::uint64_t>{"poses_dropped", 3}));
  EXPECT_TRUE(r.components[1].rejections.empty());
  const bool warned = std::any_of(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
    return w.find("estimator: imu_future 1 poses_dropped 3") != std::string::npos;
  });
  EXPECT_TRUE(warned);
  const std::string text = to_text(r);
  EXPECT_NE(text.find("! imu_future 1, poses_dropped 3"), std::string::npos) << text;
  EXPECT_NE(to_json(r, {}).find("\"rejections\": {\"imu_future\": 1, \"poses_dropped\": 3}"), std::string::npos)
      << to_json(r, {});
}

// Dropped sequence numbers: missing before the first (late start) apart from gaps in the middle; the
// rate counts the messages over their stamp span, the wall rate over their receive times. Status rates
// are per component, its sequence numbers per process (one writer).
// A writer killed and respawned (issue 20): the 1 kHz imu stops at 2.000 s, the new writer's first sample
// recorded is its number 40 at 2.300 s (the first ones missed while it was discovered). The silence is one
// outage [2.000 s, 2.300 s], the numbers' drop one writer restart; each life's numbers are analysed on
// their own (no duplicates, no gaps), and a 30 ms stall (under 10 periods and 50 ms) is no outage.
TEST(FlightReport, ARespawnedWriterIsOneRestartAndOneOutage) {
  SyntheticRecording rec(temp_path("respawn.mcap"));
  std::uint64_t log_ns = 7 * kSecond;
  auto imu_at = [&](std::uint64_t stamp_ns, std::uint64_t seq) {
    msg::ImuSample imu;
    imu.header(header(stamp_ns, stamp_ns, seq));
    log_ns += kMs;
    rec.write("mavstack/imu", imu, log_ns, log_ns);
  };
  for (std::uint64_t k = 1; k <= 2000; ++k) {
    if (k <= 1000 || k > 1030) imu_at(k * kMs, k);  // k 1001..1030: a 30 ms stall
  }
  for (std::uint64_t k = 40; k <= 500; ++k) imu_at(2300 * kMs + (k - 40) * kMs, k);
  const FlightReport r = analyze(rec.load(), kNominal);
  ASSERT_EQ(r.topics.size(), 1u);
  const TopicReport& imu = r.topics[0];
  EXPECT_EQ(imu.writer_restarts, 1u);
  ASSERT_EQ(imu.outages.size(), 1u);
  EXPECT_EQ(imu.outages[0].first, 2000 * kMs);
  EXPECT_EQ(imu.outages[0].second, 2300 * kMs);
  EXPECT_EQ(imu.duplicates, 0u);
  EXPECT_EQ(imu.seq_gaps, 1u);  // the stall's 30 numbers
  EXPECT_EQ(imu.lost_in_gaps, 30u);
  EXPECT_EQ(imu.first_seq, 1u);
  EXPECT_EQ(imu.last_seq, 500u);
}

TEST(FlightReport, SequenceGapsAndRatesAreExact) {
  SyntheticRecording rec(temp_path("gaps.mcap"));
  const std::vector<std::uint64_t> dropped = {20, 21, 22, 50};
  std::uint64_t count = 0;
  for (std::uint64_t seq = 5; seq <= 100; ++seq) {
    if (std::find(dropped.begin(), dropped.end(), seq) != dropped.end()) continue;
    msg::ImuSample imu;
    imu.header(header(seq * kMs, seq * kMs, seq));
    rec.write("mavstack/imu", imu, 7 * kSecond + seq * 2 * kMs, 7 * kSecond + seq * 2 * kMs);
    ++count;
  }
  // Status at 2 Hz: two processes with a component each (numbered 1..10 per process), and one process
  // hosting two components whose statuses share its writer's numbers (1..20, interleaved).
  const auto status = [&](const char* process, std::uint32_t pid, const char* component, std::uint64_t k,
                          std::uint64_t seq) {
    msg::ComponentStatus s;
    s.header(header(k * 500 * kMs, k * 500 * kMs, seq));
    s.component_name(component);
    s.process_name(process);
    s.pid(pid);
    rec.write("mavstack/status", s);
  };
  for (std::uint64_t k = 1; k <= 10; ++k) {
    status("estimator_process", 11, "estimator", k, k);
    status("plant_process", 12, "plant", k, k);
    status("composed", 13, "rate_controller", k, 2 * k - 1);
    status("composed", 13, "allocator", k, 2 * k);
  }
  const FlightReport r = analyze(rec.load(), kNominal);
  ASSERT_EQ(r.topics.size(), 6u);
  const TopicReport& imu = r.topics[0];
  EXPECT_EQ(imu.topic, "mavstack/imu");
  EXPECT_EQ(imu.count, count);
  EXPECT_TRUE(imu.numbered);
  EXPECT_EQ(imu.first_seq, 5u);
  EXPECT_EQ(imu.last_seq, 100u);
  EXPECT_EQ(imu.missing_before_first, 4u);
  EXPECT_EQ(imu.seq_gaps, 2u);
  EXPECT_EQ(imu.lost_in_gaps, 4u);
  EXPECT_EQ(imu.first_stamp_ns, 5 * kMs);
  EXPECT_EQ(imu.last_stamp_ns, 100 * kMs);
  const double span_s = 95e-3;
  EXPECT_NEAR(imu.rate_hz, static_cast<double>(count - 1) / span_s, 1e-9);
  EXPECT_NEAR(imu.rate_ratio, static_cast<double>(count - 1) / span_s / 1000.0, 1e-12);
  EXPECT_NEAR(imu.wall_rate_hz, static_cast<double>(count - 1) / (2.0 * span_s), 1e-9);
  const char* components[] = {"estimator", "plant", "rate_controller", "allocator"};
  for (std::size_t i = 1; i <= 4; ++i) {
    const TopicReport& s = r.topics[i];
    EXPECT_EQ(s.topic, "mavstack/status");
    EXPECT_EQ(s.writer, components[i - 1]);
    EXPECT_EQ(s.count, 10u);
    EXPECT_EQ(s.numbered, i <= 2) << s.writer;  // a shared writer's numbers are not the component's
    EXPECT_EQ(s.first_seq, i <= 2 ? 1u : 0u);
    EXPECT_EQ(s.seq_gaps + s.lost_in_gaps + s.missing_before_first + s.duplicates, 0u) << s.writer;
    EXPECT_NEAR(s.rate_hz, 2.0, 1e-12);
    EXPECT_NEAR(s.rate_ratio, 1.0, 1e-12);
  }
  const TopicReport& composed = r.topics[5];
  EXPECT_EQ(composed.writer, "process composed:13");
  EXPECT_EQ(composed.count, 20u);
  EXPECT_TRUE(composed.numbered);
  EXPECT_EQ(composed.first_seq, 1u);
  EXPECT_EQ(composed.seq_gaps + composed.lost_in_gaps + composed.duplicates, 0u);
  EXPECT_NEAR(composed.nominal_hz, 4.0, 1e-12);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings.back().find("mavstack/imu 4"), std::string::npos) << r.warnings.back();
}

// Chain latencies from known publish times: sample k (1..100) takes k us to the estimate, 2k us to the
// outer loop, 10 us to the rate loop, 5 us to the allocator; end to end 3k + 15 us.
TEST(FlightReport, LatencyPercentilesFromPublishTimes) {
  SyntheticRecording rec(temp_path("latency.mcap"));
  const std::uint64_t kUs = 1000;
  for (std::uint64_t k = 1; k <= 100; ++k) {
    const std::uint64_t s = k * kMs;                 // IMU stamp
    const std::uint64_t t0 = 9 * kSecond + k * kMs;  // IMU publish (wall)
    msg::ImuSample imu;
    imu.header(header(s, s, k));
    rec.write("mavstack/imu", imu, t0, t0);
    // Downstream stamps differ from the IMU stamp on purpose: the link is sample_stamp_ns.
    msg::VehicleState v;
    v.header(header(s + 1, s, k));
    rec.write("mavstack/vehicle_state", v, t0, t0 + k * kUs);
    msg::RateThrustCommand c;
    c.header(header(s + 2, s, k));
    rec.write("mavstack/rate_thrust_command", c, t0, t0 + 3 * k * kUs);
    msg::AngularAccelThrust a;
    a.header(header(s + 3, s, k));
    rec.write("mavstack/angular_accel_thrust", a, t0, t0 + (3 * k + 10) * kUs);
    if (k == 50) {  // a repeated output for the same IMU sample is not a second latency
      a.header(header(s + 3, s, 101));
      rec.write("mavstack/angular_accel_thrust", a, t0, t0 + 999 * kMs);
    }
    msg::RotorCommand n;
    n.header(header(s + 4, s, k));
    rec.write("mavstack/rotor_command", n, t0, t0 + (3 * k + 15) * kUs);
  }
  msg::RotorCommand orphan;  // answers an IMU sample that is not in the recording
  orphan.header(header(500 * kMs, 500 * kMs, 101));
  rec.write("mavstack/rotor_command", orphan, 20 * kSecond, 20 * kSecond);

  const FlightReport r = analyze(rec.load(), kNominal);
  ASSERT_EQ(r.latency.size(), 5u);
  struct Expected {
    const char* hop;
    double p50, p99, max;
  };
  const Expected expected[] = {{"imu->vehicle_state", 50, 99, 100},
                               {"vehicle_state->rate_thrust_command", 100, 198, 200},
                               {"rate_thrust_command->angular_accel_thrust", 10, 10, 10},
                               {"angular_accel_thrust->rotor_command", 5, 5, 5},
                               {"end_to_end", 3 * 50 + 15, 3 * 99 + 15, 3 * 100 + 15}};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(r.latency[i].hop, expected[i].hop);
    EXPECT_EQ(r.latency[i].count, 100u) << expected[i].hop;
    EXPECT_NEAR(r.latency[i].p50_us, expected[i].p50, 1e-9) << expected[i].hop;
    EXPECT_NEAR(r.latency[i].p99_us, expected[i].p99, 1e-9) << expected[i].hop;
    EXPECT_NEAR(r.latency[i].max_us, expected[i].max, 1e-9) << expected[i].hop;
  }
}

// 3-sigma consistency over STATE_OK samples: sigma 0.1 m; x inside for 8 of 10, y for 5, z for all,
// all three for 4 (the x and y outliers overlap in one sample). Non-ok samples with 1 m errors are left out.
TEST(FlightReport, EstimatorConsistencyFractionsAreExact) {
  SyntheticRecording rec(temp_path("consistency.mcap"));
  const double kVariance = 0.01;  // sigma 0.1 m
  const double in = 0.29, out = 0.31;
  for (std::uint64_t k = 0; k < 10; ++k) {
    const std::uint64_t stamp = k * kMs;
    const Eigen::Vector3d truth(1.0, 2.0, 3.0);
    const Eigen::Vector3d e(k < 2 ? out : in, (k >= 1 && k < 6) ? -out : -in, in);
    rec.truth(stamp, k + 1, truth, Eigen::Vector3d::Zero());
    rec.state(stamp, k + 1, truth + e, kVariance, true);
  }
  for (std::uint64_t k = 10; k < 20; ++k) {
    rec.truth(k * kMs, k + 1, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    rec.state(k * kMs, k + 1, Eigen::Vector3d::Ones(), kVariance, false);
  }
  const FlightReport r = analyze(rec.load(), kNominal);
  EXPECT_EQ(r.estimator.samples, 10u);
  EXPECT_DOUBLE_EQ(r.estimator.within_3sigma.x(), 0.8);
  EXPECT_DOUBLE_EQ(r.estimator.within_3sigma.y(), 0.5);
  EXPECT_DOUBLE_EQ(r.estimator.within_3sigma.z(), 1.0);
  EXPECT_DOUBLE_EQ(r.estimator.within_3sigma_all, 0.4);  // k = 6..9
}

// A file cut inside its last chunk gives the messages of the complete chunks before the cut, analysed
// as usual; the result is a prefix of the full recording.
TEST(FlightReport, TruncatedFileIsAnalysedUpToTheCut) {
  const std::string full = temp_path("full.mcap"), cut = temp_path("cut.mcap");
  recorder::McapWriterOptions small_chunks;
  small_chunks.chunk_size_bytes = 8 * 1024;
  {
    SyntheticRecording rec(full, small_chunks);
    write_two_phase_flight(&rec);
    rec.mcap().close();
  }
  const auto size = std::filesystem::file_size(full);
  {
    std::ifstream in(full, std::ios::binary);
    std::vector<char> bytes(size);
    in.read(bytes.data(), static_cast<std::streamsize>(size));
    std::ofstream out(cut, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(size / 2));  // about half: inside a chunk
  }
  const Recording whole = load_recording(full);
  const Recording part = load_recording(cut);
  EXPECT_EQ(whole.damage_warning, "");
  EXPECT_EQ(part.damage_warning.rfind("warning: " + cut + ": ", 0), 0u) << part.damage_warning;
  EXPECT_NE(part.damage_warning.find("cut short"), std::string::npos) << part.damage_warning;
  ASSERT_GT(part.truth.size(), 1000u);  // past the first phase's start (1 s of 0.5 .. 3.5 s)
  ASSERT_LT(part.truth.size(), whole.truth.size());
  for (std::size_t i = 0; i < part.truth.size(); ++i) ASSERT_EQ(part.truth[i].stamp_ns, whole.truth[i].stamp_ns);
  const FlightReport r = analyze(part, kNominal);
  ASSERT_EQ(r.phases.size(), 2u);
  EXPECT_GT(r.phases[0].tracking.samples, 0u);
  EXPECT_NEAR(r.phases[0].tracking.rms_m(), kOffsetX, kTol);
  EXPECT_NEAR(r.phases[0].tracking.max_m, kOffsetX, kTol);
  // What the cut left of each phase is counted; a phase with under 99 % of its samples is a warning.
  std::size_t short_phases = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    std::uint64_t in_phase = 0;
    for (const TruthSample& t : part.truth)
      in_phase += t.stamp_ns >= (i + 1) * kSecond && t.stamp_ns < (i + 2) * kSecond;
    EXPECT_EQ(r.phases[i].truth_samples, in_phase);
    short_phases += in_phase < 990;
  }
  EXPECT_GE(short_phases, 1u);
  EXPECT_EQ(r.warnings.size(), short_phases);
}

// A sample shorter than the 4-byte encapsulation header, empty included, is undecodable (fuzz_cdr: an empty one
// was copied from a null payload buffer, undefined behaviour).
TEST(RecordingLoader, SamplesShorterThanTheirHeaderAreUndecodable) {
  const std::uint8_t bytes[4] = {0x00, 0x01, 0x00, 0x00};  // CDR_LE header, no body
  for (const msg::TypeEntry& type : msg::type_table()) {
    void* sample = type.create_sample();
    for (std::size_t size = 0; size < 4; ++size) {
      EXPECT_FALSE(msg::deserialize_cdr(type, size == 0 ? nullptr : bytes, size, sample)) << type.name << ", " << size;
    }
    type.destroy_sample(sample);
  }
}

// The decoder enforces the IDL's sequence bounds (Fast CDR's generated code does not): a Trajectory up to
// 256 segments decodes; one claiming more, even with the bytes for one byte per element, does not.
TEST(RecordingLoader, SequencesOverTheirIdlBoundAreUndecodable) {
  constexpr std::uint32_t kMaxSegments = 256;      // trajectory.idl: sequence<TrajectorySegment, 256>
  constexpr std::uint32_t kClaimed = 190'000;      // the hostile file's claim
  const msg::TypeEntry& type = msg::type_entry<msg::Trajectory>();
  msg::Trajectory t;
  t.segments().resize(kMaxSegments);
  msg::Trajectory decoded;
  std::vector<std::uint8_t> cdr = msg::serialize_cdr(type, &t);
  EXPECT_TRUE(msg::deserialize_cdr(type, cdr.data(), cdr.size(), &decoded));
  EXPECT_EQ(decoded.segments().size(), kMaxSegments);
  t.segments().resize(kMaxSegments + 1);
  cdr = msg::serialize_cdr(type, &t);
  EXPECT_FALSE(msg::deserialize_cdr(type, cdr.data(), cdr.size(), &decoded));

  // An empty Trajectory's CDR ends with the segment count: claim more, with one byte per claimed element
  // (what Fast CDR checks), both above and below the largest legal sample's size.
  const msg::Trajectory no_segments;
  const std::vector<std::uint8_t> empty = msg::serialize_cdr(type, &no_segments);
  ASSERT_GE(empty.size(), 8u);
  const auto claiming = [&](std::uint32_t claim) {
    std::vector<std::uint8_t> hostile = empty;
    for (std::size_t i = 0; i < 4; ++i) {  // CDR_LE, as serialize_cdr writes it
      hostile.at(hostile.size() - 4 + i) = static_cast<std::uint8_t>(claim >> (8 * i));
    }
    hostile.resize(hostile.size() + claim);
    return hostile;
  };
  for (const std::uint32_t claim : {kMaxSegments + 1, 1000u, kClaimed}) {
    const std::vector<std::uint8_t> hostile = claiming(claim);
    EXPECT_FALSE(msg::deserialize_cdr(type, hostile.data(), hostile.size(), &decoded)) << claim;
  }

  msg::TrajectoryRequest request;
  request.segment_times().resize(256);  // bound 255
  cdr = msg::serialize_cdr(msg::type_entry<msg::TrajectoryRequest>(), &request);
  msg::TrajectoryRequest decoded_request;
  EXPECT_FALSE(msg::deserialize_cdr(msg::type_entry<msg::TrajectoryRequest>(), cdr.data(), cdr.size(), &decoded_request));
  msg::ComponentStatus status;
  status.counters().resize(33);  // bound 32
  cdr = msg::serialize_cdr(msg::type_entry<msg::ComponentStatus>(), &status);
  msg::ComponentStatus decoded_status;
  EXPECT_FALSE(msg::deserialize_cdr(msg::type_entry<msg::ComponentStatus>(), cdr.data(), cdr.size(), &decoded_status));

  // In a recording: counted as undecodable, the rest of the file read as usual.
  const std::string path = temp_path("hostile_trajectory.mcap");
  {
    SyntheticRecording rec(path);
    const std::vector<std::uint8_t> hostile = claiming(kClaimed);
    const std::uint16_t channel = rec.mcap().add_channel(rec.mcap().add_schema(type.name, "omgidl", ""),
                                                         "mavstack/trajectory", "cdr");
    rec.mcap().write_message(channel, kSecond, kSecond, hostile.data(), hostile.size());
    rec.truth(kSecond, 1, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    const Recording r = rec.load();
    EXPECT_EQ(r.undecodable, 1u);
    EXPECT_EQ(r.truth.size(), 1u);
    EXPECT_EQ(r.damage_warning, "");
  }
  std::filesystem::remove(path);
}

// A missing file and a file that is not MCAP are errors that name the file.
TEST(RecordingLoader, UnreadableFilesAreErrorsNamingTheFile) {
  const std::string missing = temp_path("no_such_file.mcap");
  std::filesystem::remove(missing);
  try {
    load_recording(missing);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  const std::string text = temp_path("not_mcap.mcap");
  std::ofstream(text) << "phases: []\n";
  try {
    load_recording(text);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not an MCAP file"), std::string::npos) << e.what();
  }
}

// The JSON carries the numbers of the report (round-trip precision) and null for non-finite values.
TEST(ReportOutput, JsonCarriesTheNumbersAndNullForNonFinite) {
  FlightReport r;
  r.file = "a \"quoted\" name.mcap";
  PhaseReport p;
  p.name = "hover";
  p.tracking.add(kSecond, Eigen::Vector3d(0.03, 0.0, 0.04));
  r.phases.push_back(p);
  r.overall = p;
  LatencyReport l;
  l.hop = "end_to_end";
  r.latency.push_back(l);
  r.estimator.within_3sigma_all = std::nan("");
  const std::string json = to_json(r, {"top_view.png"});
  EXPECT_NE(json.find("\"file\": \"a \\\"quoted\\\" name.mcap\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"rms_m\": 0.05,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"max_axis_m\": [0.03, 0, 0.04]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"within_3sigma_all\": null"), std::string::npos) << json;
  EXPECT_NE(json.find("{\"hop\": \"end_to_end\", \"count\": 0, \"p50\": null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"plots\": [\"top_view.png\"]"), std::string::npos) << json;
  const std::string html = to_html(r, {"top_view.png"});
  EXPECT_NE(html.find("<img src=\"top_view.png\""), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
}
}  // namespace
}  // namespace mavstack::report
