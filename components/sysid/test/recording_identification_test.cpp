// recording -> samples -> estimator: identification on an MCAP file equals the same samples fed directly.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/allocation/geometry_registry.hpp"
#include "mavstack/msg/sensors.h"
#include "mavstack/msg/status.h"
#include "mavstack/msg/type_table.hpp"
#include "mavstack/recorder/mcap_writer.hpp"
#include "recording_identification.hpp"

namespace mavstack::sysid {
namespace {
constexpr std::uint64_t kPeriodNs = 1'000'000;       // 1 kHz imu and rotor_speeds
constexpr int kSamples = 3000;                        // 3 s: 1 s at rest, then estimation
constexpr std::uint64_t kPhaseStartNs = 1'500'000'000;  // the phase "excitation" [1.5 s, 2.5 s)
constexpr std::uint64_t kPhaseEndNs = 2'500'000'000;

allocation::AllocationSetup firefly() {
  allocation::GeometryRegistry registry;
  allocation::register_builtin_geometries(registry);
  return allocation::load_allocation_file(std::string(MAVSTACK_SOURCE_DIR) + "/deploy/vehicles/firefly.yaml", &registry);
}

// Sample i: hover-like rotor speeds (raw units) with a slow variation, a small rate and the thrust on z_B.
struct Sample {
  std::uint64_t stamp_ns;
  std::vector<std::uint16_t> raw;
  Eigen::Vector3d w_B, f_B;
};
Sample sample(int i, int rotors) {
  Sample s;
  s.stamp_ns = static_cast<std::uint64_t>(i + 1) * kPeriodNs;
  const double t = static_cast<double>(i) * 1e-3;
  for (int r = 0; r < rotors; ++r) s.raw.push_back(static_cast<std::uint16_t>(120 + std::lround(10 * std::sin(t + r))));
  s.w_B = Eigen::Vector3d(0.1 * std::sin(2 * t), 0.1 * std::cos(3 * t), 0.01);
  s.f_B = Eigen::Vector3d(0.0, 0.0, 9.81 + 0.5 * std::sin(t));
  return s;
}

RotorVector speeds_of(const Sample& s, double unit) {
  RotorVector n(static_cast<Eigen::Index>(s.raw.size()));
  for (std::size_t r = 0; r < s.raw.size(); ++r) n[static_cast<Eigen::Index>(r)] = static_cast<double>(s.raw[r]) * unit;
  return n;
}

// The recording: per step rotor_speeds then imu, one flight phase, and one imu message that does not decode.
class RecordingIdentificationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    setup_ = firefly();
    file_ = ::testing::TempDir() + "/recording_identification_test_" + std::to_string(getpid()) + ".mcap";
    recorder::McapWriter w(file_);
    const std::uint16_t schema = w.add_schema("mavstack::msg::ImuSample", "omgidl", "");
    const std::uint16_t schema2 = w.add_schema("mavstack::msg::RotorSpeeds", "omgidl", "");
    const std::uint16_t schema3 = w.add_schema("mavstack::msg::FlightPhase", "omgidl", "");
    const std::uint16_t imu = w.add_channel(schema, "mavstack/imu", "cdr");
    const std::uint16_t speeds = w.add_channel(schema2, "mavstack/rotor_speeds", "cdr");
    const std::uint16_t phase = w.add_channel(schema3, "mavstack/flight_phase", "cdr");
    msg::FlightPhase fp;
    fp.name("excitation");
    fp.start_ns(kPhaseStartNs);
    fp.end_ns(kPhaseEndNs);
    write(w, phase, 0, msg::serialize_cdr(msg::type_entry<msg::FlightPhase>(), &fp));
    const int rotors = setup_.geometry->rotor_count();
    for (int i = 0; i < kSamples; ++i) {
      const Sample s = sample(i, rotors);
      msg::RotorSpeeds rs;
      rs.header().stamp_ns(s.stamp_ns);
      rs.rotor_count(static_cast<std::uint16_t>(rotors));
      for (int r = 0; r < rotors; ++r) rs.speed_raw()[static_cast<std::size_t>(r)] = s.raw[static_cast<std::size_t>(r)];
      rs.speed_unit_rad_s(setup_.vehicle.rotor_speed_unit_rad_s);
      write(w, speeds, s.stamp_ns, msg::serialize_cdr(msg::type_entry<msg::RotorSpeeds>(), &rs));
      msg::ImuSample m;
      m.header().stamp_ns(s.stamp_ns);
      for (int k = 0; k < 3; ++k) {
        m.gyro_B()[static_cast<std::size_t>(k)] = s.w_B[k];
        m.accel_B()[static_cast<std::size_t>(k)] = s.f_B[k];
      }
      write(w, imu, s.stamp_ns, msg::serialize_cdr(msg::type_entry<msg::ImuSample>(), &m));
    }
    write(w, imu, kSamples * kPeriodNs, {0x01});  // not CDR of an ImuSample
    w.close();
  }
  void TearDown() override { std::remove(file_.c_str()); }

  static void write(recorder::McapWriter& w, std::uint16_t channel, std::uint64_t t, const std::vector<std::uint8_t>& b) {
    w.write_message(channel, t, t, b.data(), b.size());
  }

  // The same samples straight into OfflineIdentification, those inside [from, to) only.
  SysidResult direct(std::uint64_t from_ns, std::uint64_t to_ns) const {
    OfflineIdentification id(setup_);
    for (int i = 0; i < kSamples; ++i) {
      const Sample s = sample(i, setup_.geometry->rotor_count());
      if (s.stamp_ns < from_ns || s.stamp_ns >= to_ns) continue;
      id.add_rotor_speeds(s.stamp_ns, speeds_of(s, setup_.vehicle.rotor_speed_unit_rad_s));
      id.add_imu(s.stamp_ns, s.w_B, s.f_B);
    }
    return id.result();
  }

  allocation::AllocationSetup setup_;
  std::string file_;
};

void expect_same(const SysidResult& a, const SysidResult& b) {
  ASSERT_GT(a.samples_used, 0u);
  EXPECT_EQ(a.samples_used, b.samples_used);
  EXPECT_EQ(a.samples_skipped, b.samples_skipped);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(a.k[i].valid, b.k[i].valid) << i;
    if (std::isfinite(b.k[i].value)) {
      EXPECT_EQ(a.k[i].value, b.k[i].value) << i;
    }
  }
}

// The whole recording: every message counted, the bad one as undecodable, the estimates those of the
// samples fed directly (bit for bit: the same pairing and the same order).
TEST_F(RecordingIdentificationTest, WholeRecordingEqualsTheSamplesFedDirectly) {
  const RecordingIdentification r = identify_recording(file_, setup_);
  EXPECT_EQ(r.messages, 2u * kSamples + 2u);
  EXPECT_EQ(r.undecodable, 1u);
  EXPECT_EQ(r.imu, static_cast<std::uint64_t>(kSamples));
  EXPECT_EQ(r.rotor_speeds, static_cast<std::uint64_t>(kSamples));
  expect_same(r.identification.result(), direct(0, UINT64_MAX));
}

// A flight phase's window: found by name, and only its samples reach the estimator.
TEST_F(RecordingIdentificationTest, PhaseWindowKeepsOnlyItsSamples) {
  const std::optional<TimeWindow> w = find_flight_phase(file_, "excitation");
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->from_ns, kPhaseStartNs);
  EXPECT_EQ(w->to_ns, kPhaseEndNs);
  EXPECT_FALSE(find_flight_phase(file_, "hover").has_value());
  SysidOptions options;
  options.rest_duration_s = 0.1;  // the window is 1 s long
  const RecordingIdentification r = identify_recording(file_, setup_, *w, options);
  const auto in_window = static_cast<std::uint64_t>((kPhaseEndNs - kPhaseStartNs) / kPeriodNs);
  EXPECT_EQ(r.imu, in_window);
  EXPECT_EQ(r.rotor_speeds, in_window);
  OfflineIdentification id(setup_, options);
  for (int i = 0; i < kSamples; ++i) {
    const Sample s = sample(i, setup_.geometry->rotor_count());
    if (!w->contains(s.stamp_ns)) continue;
    id.add_rotor_speeds(s.stamp_ns, speeds_of(s, setup_.vehicle.rotor_speed_unit_rad_s));
    id.add_imu(s.stamp_ns, s.w_B, s.f_B);
  }
  expect_same(r.identification.result(), id.result());
}

// Not an MCAP file: the reader's error.
TEST(IdentifyRecording, NotMcapThrows) {
  EXPECT_THROW(identify_recording(std::string(MAVSTACK_SOURCE_DIR) + "/deploy/vehicles/firefly.yaml", firefly()),
               std::runtime_error);
}

// The set-up every user shares: sigma_m = unit / sqrt(12) (Eq. 19).
TEST(Identification, QuantizationSigmaIsUnitOverSqrt12) {
  EXPECT_DOUBLE_EQ(quantization_sigma(12.0), 12.0 / std::sqrt(12.0));
}
}  // namespace
}  // namespace mavstack::sysid
