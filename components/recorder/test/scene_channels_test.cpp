// SceneDeriver on recorded CDR: 1 kHz sources give 50 Hz transforms whose values are the samples', a
// trajectory gives its scene and poses, undecodable bytes give nothing and are counted.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>

#include "mavstack/msg/control.h"
#include "mavstack/msg/sensors.h"
#include "mavstack/msg/state.h"
#include "mavstack/msg/type_table.hpp"
#include "mavstack/recorder/scene_channels.hpp"
#include "trajectory_conversions.hpp"

namespace {
using namespace mavstack;
using recorder::DerivedMessage;

// Minimal XCDR1 reader for the checks: alignment from the end of the encapsulation header.
struct Reader {
  const std::vector<std::uint8_t>& b;
  std::size_t pos = 4;
  template <class T>
  T get() {
    while ((pos - 4) % sizeof(T) != 0) ++pos;
    T v;
    std::memcpy(&v, b.data() + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  std::string str() {
    const auto n = get<std::uint32_t>();
    std::string s(reinterpret_cast<const char*>(b.data() + pos), n - 1);
    pos += n;
    return s;
  }
};

template <class T>
std::vector<std::uint8_t> cdr(const T& sample) {
  return msg::serialize_cdr(msg::type_entry<T>(), &sample);
}

std::size_t channel_index(const std::string& topic) {
  const auto& c = recorder::scene_channels();
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i].topic == topic) return i;
  }
  return c.size();
}

// One second of 1 kHz ground truth: 51 transforms (first stamp, then one per 20 ms), each with the
// sample's stamp, position and attitude; the vehicle marker once.
TEST(SceneChannels, GroundTruthGivesFiftyHertzTransformsOfThePose) {
  recorder::SceneDeriver deriver;
  std::vector<DerivedMessage> out;
  for (std::uint64_t k = 1; k <= 1000; ++k) {
    msg::GroundTruth g;
    g.header().stamp_ns(k * 1'000'000);
    g.p_W({0.001 * static_cast<double>(k), 2.0, 3.0});
    g.q_WB({std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)});
    const auto bytes = cdr(g);
    deriver.on_sample("ground_truth", bytes.data(), bytes.size(), &out);
  }
  std::size_t transforms = 0, vehicles = 0;
  for (const DerivedMessage& m : out) {
    if (m.channel == channel_index("mavstack/scene/vehicle")) ++vehicles;
    if (m.channel != channel_index("mavstack/scene/tf/truth")) continue;
    Reader r{m.data};
    const auto sec = r.get<std::uint32_t>(), nsec = r.get<std::uint32_t>();
    const std::uint64_t stamp = sec * 1'000'000'000ull + nsec;
    EXPECT_EQ(r.str(), "world");
    EXPECT_EQ(r.str(), "vehicle");
    EXPECT_EQ(r.get<double>(), 0.001 * static_cast<double>(stamp / 1'000'000)) << "x = 0.001 k at stamp k ms";
    EXPECT_EQ(r.get<double>(), 2.0);
    EXPECT_EQ(r.get<double>(), 3.0);
    EXPECT_EQ(r.get<double>(), 0.0);                 // q.x
    EXPECT_EQ(r.get<double>(), 0.0);                 // q.y
    EXPECT_EQ(r.get<double>(), std::sqrt(0.5));      // q.z
    EXPECT_EQ(r.get<double>(), std::sqrt(0.5));      // q.w last
    ++transforms;
  }
  EXPECT_EQ(transforms, 51u);
  EXPECT_EQ(vehicles, 1u);
  EXPECT_EQ(deriver.undecodable(), 0u);
}

// A trajectory message gives the line scene and the poses; the scene's line starts at the first
// waypoint of the trajectory.
TEST(SceneChannels, TrajectoryGivesSceneAndPoses) {
  trajectory::Segment s;
  s.duration_s = 2.0;
  s.coefficients = Eigen::Matrix<double, 4, Eigen::Dynamic>::Zero(4, 6);
  s.coefficients.col(0) << 1.0, 2.0, 1.0, 0.0;
  s.coefficients.col(1) << 0.5, 0.0, 0.0, 0.0;
  trajectory::StampedTrajectory t{trajectory::PiecewisePolynomial({s}), 3'000'000'000ull, 7, 2};
  const auto bytes = cdr(trajectory::to_msg(t, 2'500'000'000ull));
  recorder::SceneDeriver deriver;
  std::vector<DerivedMessage> out;
  deriver.on_sample("trajectory", bytes.data(), bytes.size(), &out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].channel, channel_index("mavstack/scene/trajectory"));
  EXPECT_EQ(out[1].channel, channel_index("mavstack/scene/trajectory_poses"));
  Reader r{out[1].data};
  EXPECT_EQ(r.get<std::uint32_t>(), 2u);  // sec of the message stamp 2.5 s
  EXPECT_EQ(r.get<std::uint32_t>(), 500'000'000u);
  EXPECT_EQ(r.str(), "world");
  EXPECT_EQ(r.get<std::uint32_t>(), 11u) << "poses every 0.2 s over 2 s";
  EXPECT_EQ(r.get<double>(), 1.0);
  EXPECT_EQ(r.get<double>(), 2.0);
  EXPECT_EQ(r.get<double>(), 1.0);
}

// Truth and reference of one stamp give one tracking error, in either arrival order; estimate and truth
// one estimator error with the 3-sigma bound of the position variances.
TEST(SceneChannels, ErrorChannelsPairTheSamplesOfOneStamp) {
  for (const bool truth_first : {true, false}) {
    recorder::SceneDeriver deriver;
    std::vector<DerivedMessage> out;
    msg::GroundTruth g;
    g.header().stamp_ns(40'000'000);
    g.p_W({1.0, 2.0, 3.0});
    g.q_WB({1.0, 0.0, 0.0, 0.0});
    msg::ControllerReference r;
    r.header().stamp_ns(40'000'000);
    r.p_ref_W({1.5, 2.0, 2.0});
    msg::VehicleState v;
    v.header().stamp_ns(40'000'000);
    v.p_W({1.0, 2.5, 3.0});
    v.q_WB({1.0, 0.0, 0.0, 0.0});
    std::array<double, 15> cov{};
    cov[0] = 0.04;
    cov[1] = 0.09;
    cov[2] = 0.16;
    v.covariance_diag(cov);
    const auto gb = cdr(g), rb = cdr(r), vb = cdr(v);
    if (truth_first) deriver.on_sample("ground_truth", gb.data(), gb.size(), &out);
    deriver.on_sample("controller_reference", rb.data(), rb.size(), &out);
    deriver.on_sample("vehicle_state", vb.data(), vb.size(), &out);
    if (!truth_first) deriver.on_sample("ground_truth", gb.data(), gb.size(), &out);
    int tracking = 0, estimator = 0;
    for (const DerivedMessage& m : out) {
      if (m.channel != channel_index("mavstack/scene/tracking_error") &&
          m.channel != channel_index("mavstack/scene/estimator_error")) {
        continue;
      }
      const bool is_tracking = m.channel == channel_index("mavstack/scene/tracking_error");
      (is_tracking ? tracking : estimator)++;
      Reader rd{m.data};
      EXPECT_EQ(rd.get<std::uint64_t>(), 40'000'000u);
      const double e[3] = {rd.get<double>(), rd.get<double>(), rd.get<double>()};
      const double norm = rd.get<double>();
      const double b[3] = {rd.get<double>(), rd.get<double>(), rd.get<double>()};
      if (is_tracking) {  // truth - reference
        EXPECT_EQ(e[0], -0.5);
        EXPECT_EQ(e[1], 0.0);
        EXPECT_EQ(e[2], 1.0);
        EXPECT_EQ(b[0], 0.0);
      } else {            // estimate - truth, 3 sigma
        EXPECT_EQ(e[1], 0.5);
        EXPECT_DOUBLE_EQ(b[0], 0.6);
        EXPECT_DOUBLE_EQ(b[1], 0.9);
        EXPECT_DOUBLE_EQ(b[2], 1.2);
      }
      EXPECT_DOUBLE_EQ(norm, std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]));
    }
    EXPECT_EQ(tracking, 1) << (truth_first ? "truth first" : "truth last");
    EXPECT_EQ(estimator, 1) << (truth_first ? "truth first" : "truth last");
  }
}

// Bytes that are not a sample of the topic's type derive nothing and are counted; other topics are ignored.
TEST(SceneChannels, UndecodableSamplesAreCountedNotDerived) {
  recorder::SceneDeriver deriver;
  std::vector<DerivedMessage> out;
  const std::vector<std::uint8_t> junk{0, 1, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  deriver.on_sample("vehicle_state", junk.data(), junk.size(), &out);
  deriver.on_sample("trajectory", junk.data(), junk.size(), &out);
  deriver.on_sample("imu", junk.data(), junk.size(), &out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(deriver.undecodable(), 2u);
}
}  // namespace
