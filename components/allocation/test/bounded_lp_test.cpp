#include "src/bounded_lp.hpp"

#include <gtest/gtest.h>

namespace mavstack::allocation::detail {
namespace {

// max x0 + x1 with x0 + 2 x1 = 2 on [0, 1]^2: the optimum is x = (1, 0.5).
TEST(BoundedLp, SolvesSmallProgram) {
  LpMatrix e(1, 2);
  e << 1.0, 2.0;
  LpVector b(1);
  b << 2.0;
  LpVector c(2);
  c << -1.0, -1.0;
  LpVector x;
  ASSERT_TRUE(solve_bounded_lp(e, b, c, LpVector::Zero(2), LpVector::Ones(2), &x));
  EXPECT_NEAR(x(0), 1.0, 1e-12);
  EXPECT_NEAR(x(1), 0.5, 1e-12);
}

// x0 + x1 = 3 on [0, 1]^2 has no solution.
TEST(BoundedLp, ReportsInfeasible) {
  LpMatrix e(1, 2);
  e << 1.0, 1.0;
  LpVector b(1);
  b << 3.0;
  LpVector x;
  EXPECT_FALSE(solve_bounded_lp(e, b, LpVector::Zero(2), LpVector::Zero(2), LpVector::Ones(2), &x));
}

// Redundant rows and negative right-hand sides (x0 - x1 = -0.5 twice) are handled.
TEST(BoundedLp, RedundantRowsAndNegativeRhs) {
  LpMatrix e(2, 2);
  e << 1.0, -1.0, 2.0, -2.0;
  LpVector b(2);
  b << -0.5, -1.0;
  LpVector c(2);
  c << 1.0, 0.0;  // min x0
  LpVector x;
  ASSERT_TRUE(solve_bounded_lp(e, b, c, LpVector::Constant(2, -1.0), LpVector::Ones(2), &x));
  EXPECT_NEAR(x(0), -1.0, 1e-12);
  EXPECT_NEAR(x(1), -0.5, 1e-12);
}

}  // namespace
}  // namespace mavstack::allocation::detail
