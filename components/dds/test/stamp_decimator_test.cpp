// StampDecimator: the first stamp of each period of the stamp clock, from the stamps alone.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "mavstack/dds/decimated_writer.hpp"

namespace mavstack::dds {
namespace {
std::vector<std::uint64_t> picked(std::uint64_t period_ns, const std::vector<std::uint64_t>& stamps) {
  StampDecimator d(period_ns);
  std::vector<std::uint64_t> out;
  for (const std::uint64_t s : stamps) {
    if (d.take(s)) out.push_back(s);
  }
  return out;
}

TEST(StampDecimator, OneKilohertzToFiftyHertzPicksTheGrid) {
  std::vector<std::uint64_t> stamps;
  for (std::uint64_t k = 0; k <= 100; ++k) stamps.push_back(k * 1'000'000);
  EXPECT_EQ(picked(20'000'000, stamps),
            (std::vector<std::uint64_t>{0, 20'000'000, 40'000'000, 60'000'000, 80'000'000, 100'000'000}));
}

TEST(StampDecimator, JitteredStampsGiveTheFirstOfEachPeriod) {
  // A real IMU's stamps are not on the grid: the first stamp at or after each multiple of 20 ms.
  EXPECT_EQ(picked(20'000'000, {300'000, 1'700'000, 19'900'000, 20'100'000, 21'000'000, 39'999'999, 40'000'001}),
            (std::vector<std::uint64_t>{300'000, 20'100'000, 40'000'001}));
}

TEST(StampDecimator, RepeatsAndStampsGoingBackAreNotPicked) {
  EXPECT_EQ(picked(20'000'000, {20'000'000, 20'000'000, 5'000'000, 39'000'000, 40'000'000}),
            (std::vector<std::uint64_t>{20'000'000, 40'000'000}));
}

TEST(StampDecimator, AGapPicksTheNextStampOnce) {
  EXPECT_EQ(picked(20'000'000, {0, 1'000'000, 95'000'000, 96'000'000, 100'000'000}),
            (std::vector<std::uint64_t>{0, 95'000'000, 100'000'000}));
}

TEST(StampDecimator, ZeroPeriodIsRefused) { EXPECT_THROW(StampDecimator(0), std::invalid_argument); }
}  // namespace
}  // namespace mavstack::dds
