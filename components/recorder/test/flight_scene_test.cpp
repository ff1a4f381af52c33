// The flight scene's pure functions: transforms equal the poses they come from, the trajectory line is
// the polynomial sampled, decimation keeps the first sample of each period, and the CDR and schema text
// are laid out as XCDR1 and OMG IDL want them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "mavstack/recorder/flight_scene.hpp"
#include "mavstack/recorder/foxglove_messages.hpp"

namespace {
using namespace mavstack::recorder;
using mavstack::trajectory::PiecewisePolynomial;
using mavstack::trajectory::Segment;

constexpr unsigned kSeed = 19;
constexpr int kCases = 200;

// Two quintic-ish segments with arbitrary coefficients: the line must follow them, not a straight path.
PiecewisePolynomial two_segments() {
  Segment a, b;
  a.duration_s = 1.5;
  b.duration_s = 0.7;
  a.coefficients.resize(4, 4);
  b.coefficients.resize(4, 4);
  a.coefficients << 0.0, 1.0, 0.5, -0.1,  1.0, 0.0, -0.3, 0.2,  1.0, 0.2, 0.0, 0.05,  0.0, 0.3, 0.0, 0.0;
  b.coefficients << 2.0, -1.0, 0.1, 0.0,  0.5, 0.4, 0.0, 0.0,  1.7, 0.0, 0.1, 0.0,  0.45, 0.0, 0.2, 0.0;
  return PiecewisePolynomial({a, b});
}

// The transform of B in W carries exactly the pose: translation p_W, and a rotation that maps body vectors
// as R_WB does (Foxglove's x, y, z, w components of q_WB).
TEST(FlightScene, FrameTransformEqualsThePose) {
  std::mt19937 rng(kSeed);
  std::normal_distribution<double> n(0.0, 2.0);
  for (int i = 0; i < kCases; ++i) {
    const Eigen::Vector3d p(n(rng), n(rng), n(rng));
    const Eigen::Quaterniond q = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
    const auto t = scene::frame_transform(1'234'567'890'123ull, "world", "vehicle", p, q);
    EXPECT_EQ(t.timestamp.sec, 1234u);
    EXPECT_EQ(t.timestamp.nsec, 567'890'123u);
    EXPECT_EQ(t.parent_frame_id, "world");
    EXPECT_EQ(t.child_frame_id, "vehicle");
    EXPECT_EQ(Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z), p) << "case " << i;
    const Eigen::Quaterniond back(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z);
    const Eigen::Vector3d v_B(n(rng), n(rng), n(rng));
    EXPECT_LT((back * v_B - q.toRotationMatrix() * v_B).norm(), 1e-12) << "case " << i << ", seed " << kSeed;
  }
}

// The line's points are the polynomial's positions at 0, step, 2 step, ... and at its end; one waypoint
// sphere at the start and at each segment's end.
TEST(FlightScene, TrajectoryLineIsThePolynomialSampled) {
  const PiecewisePolynomial poly = two_segments();
  constexpr double kStep = 0.1;
  const auto update = scene::trajectory_scene(5'000'000'000ull, poly, 7'000'000'000ull, 3, kStep);
  ASSERT_EQ(update.entities.size(), 1u);
  const auto& e = update.entities[0];
  EXPECT_EQ(e.id, "trajectory");
  EXPECT_EQ(e.frame_id, scene::kWorldFrame);
  ASSERT_EQ(e.lines.size(), 1u);
  const auto& points = e.lines[0].points;
  EXPECT_EQ(e.lines[0].type, foxglove::LineType::kLineStrip);
  ASSERT_EQ(points.size(), 23u) << "0, 0.1, ..., 2.1 and the end 2.2";
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double t = std::min(static_cast<double>(k) * kStep, poly.duration());
    const Eigen::Vector3d want = poly.sample(t).p_W;
    EXPECT_LT((Eigen::Vector3d(points[k].x, points[k].y, points[k].z) - want).norm(), 1e-12) << "point " << k;
  }
  ASSERT_EQ(e.spheres.size(), 3u);
  for (const auto& [i, t] : {std::pair{0, 0.0}, std::pair{1, 1.5}, std::pair{2, 2.2}}) {
    const auto& c = e.spheres[static_cast<std::size_t>(i)].pose.position;
    EXPECT_LT((Eigen::Vector3d(c.x, c.y, c.z) - poly.sample(t).p_W).norm(), 1e-12) << "waypoint " << i;
  }
  EXPECT_EQ(e.metadata[0].key, "trajectory_id");
  EXPECT_EQ(e.metadata[0].value, "3");
}

// Poses along the trajectory carry its yaw as a rotation about z_W.
TEST(FlightScene, TrajectoryPosesCarryYaw) {
  const PiecewisePolynomial poly = two_segments();
  const auto poses = scene::trajectory_poses(0, poly, 0.5);
  ASSERT_EQ(poses.poses.size(), 6u) << "0, 0.5, 1, 1.5, 2, 2.2";
  for (std::size_t k = 0; k < poses.poses.size(); ++k) {
    const double t = std::min(0.5 * static_cast<double>(k), poly.duration());
    const auto& o = poses.poses[k].orientation;
    const double yaw = poly.sample(t).yaw;
    EXPECT_NEAR(o.w, std::cos(yaw / 2), 1e-12);
    EXPECT_NEAR(o.z, std::sin(yaw / 2), 1e-12);
    EXPECT_EQ(o.x, 0.0);
    EXPECT_EQ(o.y, 0.0);
  }
}

// sample_times ends exactly at the duration, adds no duplicate on the grid, and rejects a zero step.
TEST(FlightScene, SampleTimesEndAtTheDuration) {
  EXPECT_EQ(scene::sample_times(1.0, 0.5), (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(scene::sample_times(1.2, 0.5), (std::vector<double>{0.0, 0.5, 1.0, 1.2}));
  EXPECT_EQ(scene::sample_times(0.0, 0.5), (std::vector<double>{0.0}));
  EXPECT_THROW(scene::sample_times(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(scene::sample_times(NAN, 0.1), std::invalid_argument);
}

// 1 kHz stamps decimated to 50 Hz: the first stamp of each 20 ms window, once; late stamps of a window
// already taken are dropped.
TEST(FlightScene, DecimatorKeepsTheFirstSampleOfEachPeriod) {
  scene::StampDecimator d(20'000'000);
  std::vector<std::uint64_t> kept;
  for (std::uint64_t k = 1; k <= 1000; ++k) {
    if (d.take(k * 1'000'000)) kept.push_back(k * 1'000'000);
  }
  ASSERT_EQ(kept.size(), 51u) << "1 ms (window 0), then 20, 40, ..., 1000 ms";
  EXPECT_EQ(kept[0], 1'000'000u);
  for (std::size_t i = 1; i < kept.size(); ++i) EXPECT_EQ(kept[i], 20'000'000u * i);
  EXPECT_FALSE(d.take(999'000'000)) << "a late sample of an earlier window";
  EXPECT_THROW(scene::StampDecimator(0), std::invalid_argument);
}

// The reference entity puts a sphere at p_ref and an arrow along its yaw.
TEST(FlightScene, ReferenceSceneMarksThePointAndYaw) {
  const auto u = scene::reference_scene(1, Eigen::Vector3d(1, 2, 3), M_PI / 2);
  ASSERT_EQ(u.entities.size(), 1u);
  const auto& e = u.entities[0];
  ASSERT_EQ(e.spheres.size(), 1u);
  EXPECT_EQ(e.spheres[0].pose.position.x, 1.0);
  EXPECT_EQ(e.spheres[0].pose.position.z, 3.0);
  ASSERT_EQ(e.arrows.size(), 1u);
  EXPECT_NEAR(e.arrows[0].pose.orientation.z, std::sqrt(0.5), 1e-12);
}

// XCDR1 layout of a FrameTransform: header 00 01 00 00, uint32s, strings with length and NUL padded to
// 4, doubles aligned to 8 counted from the end of the header.
TEST(FoxgloveMessages, FrameTransformCdrLayout) {
  foxglove::FrameTransform t;
  t.timestamp = {1, 2};
  t.parent_frame_id = "w";
  t.child_frame_id = "vehicle";
  t.translation = {1.5, -2.0, 3.25};
  t.rotation = {0.0, 0.0, 0.0, 1.0};
  const auto b = foxglove::serialize(t);
  // body: sec 0, nsec 4, len 8 ("w\0" 12..13), pad, len 16, "vehicle\0" 20..27, pad, doubles from 32.
  ASSERT_EQ(b.size(), 4u + 32u + 7u * 8u);
  EXPECT_EQ(std::vector<std::uint8_t>(b.begin(), b.begin() + 4), (std::vector<std::uint8_t>{0, 1, 0, 0}));
  std::uint32_t u = 0;
  std::memcpy(&u, b.data() + 4 + 8, 4);
  EXPECT_EQ(u, 2u) << "string length counts the NUL";
  std::memcpy(&u, b.data() + 4 + 16, 4);
  EXPECT_EQ(u, 8u);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(b.data() + 4 + 20)), "vehicle");
  double x = 0, w = 0;
  std::memcpy(&x, b.data() + 4 + 32, 8);
  std::memcpy(&w, b.data() + 4 + 32 + 48, 8);
  EXPECT_EQ(x, 1.5);
  EXPECT_EQ(w, 1.0);
}

// The schema text holds every type the root needs, each once, dependencies first, no preprocessor lines.
TEST(FoxgloveMessages, SchemaTextIsSelfContained) {
  const std::string s = foxglove::schema_text("SceneUpdate");
  EXPECT_EQ(s.find('#'), std::string::npos);
  for (const char* type : {"Time", "Duration", "Color", "Pose", "LinePrimitive", "SceneEntity", "SceneEntityDeletion"}) {
    const std::string decl = std::string(type == std::string("LineType") ? "enum " : "struct ") + type + " {";
    const auto at = s.find(decl);
    ASSERT_NE(at, std::string::npos) << type;
    EXPECT_EQ(s.find(decl, at + 1), std::string::npos) << type << " twice";
    EXPECT_LT(at, s.find("struct SceneUpdate {")) << type << " after its user";
  }
  EXPECT_LT(s.find("struct Pose {"), s.find("struct ArrowPrimitive {"));
  EXPECT_EQ(foxglove::schema_name("FrameTransform"), "foxglove::FrameTransform");
  EXPECT_THROW(foxglove::schema_text("NoSuchType"), std::invalid_argument);
}
}  // namespace
