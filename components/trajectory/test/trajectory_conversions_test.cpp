#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "trajectory_conversions.hpp"

namespace mavstack::trajectory {
namespace {
// A trajectory survives the message both ways: identical samples everywhere, ids and start time kept.
TEST(TrajectoryConversions, RoundTripKeepsEverySample) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0), dur(0.1, 2.0);
  std::vector<Segment> segs(5);
  for (auto& s : segs) {
    s.duration_s = dur(rng);
    s.coefficients = Eigen::Matrix<double, 4, Eigen::Dynamic>::NullaryExpr(4, 11, [&] { return u(rng); });
  }
  StampedTrajectory in{PiecewisePolynomial(segs), 123456789ull, 17, 4};
  const msg::Trajectory m = to_msg(in, 99);
  EXPECT_EQ(m.degree(), 10);
  EXPECT_EQ(m.segments()[2].coeff_z()[11], 0.0);  // unused high coefficients are zero
  const StampedTrajectory out = to_core(m);
  EXPECT_EQ(out.start_time_ns, 123456789ull);
  EXPECT_EQ(out.trajectory_id, 17u);
  EXPECT_EQ(out.request_id, 4u);
  for (double t = 0.0; t < in.polynomial.duration(); t += 0.013) {
    const FlatState a = in.polynomial.sample(t), b = out.polynomial.sample(t);
    EXPECT_EQ(a.p_W, b.p_W);
    EXPECT_EQ(a.s_W, b.s_W);
    EXPECT_EQ(a.yaw_rate, b.yaw_rate);
  }
}

// A malformed message is refused, not flown: no segments, a bad duration, a degree over 12.
TEST(TrajectoryConversions, MalformedMessagesAreRefused) {
  msg::Trajectory m;
  m.degree(10);
  EXPECT_THROW(to_core(m), std::invalid_argument);
  msg::TrajectorySegment s;
  s.duration_s(-1.0);
  m.segments().push_back(s);
  EXPECT_THROW(to_core(m), std::invalid_argument);
  m.segments()[0].duration_s(1.0);
  m.segments()[0].coeff_x()[0] = std::nan("");
  EXPECT_THROW(to_core(m), std::invalid_argument);
  m.segments()[0].coeff_x()[0] = 0.0;
  m.degree(13);
  EXPECT_THROW(to_core(m), std::invalid_argument);
  m.degree(10);
  EXPECT_NO_THROW(to_core(m));
}
}  // namespace
}  // namespace mavstack::trajectory
