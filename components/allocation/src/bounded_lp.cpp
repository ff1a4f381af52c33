#include "bounded_lp.hpp"

#include <cassert>
#include <cmath>

namespace mavstack::allocation::detail {
namespace {

// Standard form of the shifted problem y = x - lo: rows [E 0 I_m | b - E lo] (artificials I_m)
// and [I_n I_n 0 | hi - lo] (upper-bound slacks), all variables >= 0.
constexpr int kMaxTableauRows = kLpMaxRows + kLpMaxVariables;
constexpr int kMaxTableauCols = 2 * kLpMaxVariables + kLpMaxRows + 1;
using Tableau = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxTableauRows, kMaxTableauCols>;
using CostRow = Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxTableauCols>;
using Basis = Eigen::Matrix<int, Eigen::Dynamic, 1, 0, kMaxTableauRows, 1>;

constexpr double kPivotTolerance = 1e-12;
constexpr double kCostTolerance = 1e-12;
constexpr int kMaxPivots = 500;  // far above what Bland's rule needs here; a guard, not a limit

void pivot(Tableau& t, CostRow& d, Basis& basis, int row, int col) {
  t.row(row) /= t(row, col);
  for (int r = 0; r < t.rows(); ++r) {
    if (r != row && t(r, col) != 0.0) {
      t.row(r) -= t(r, col) * t.row(row);
    }
  }
  d -= d(col) * t.row(row);
  basis(row) = col;
}

// Reduced costs of `cost` for the current basis; d(rhs) = -objective.
void price(const Tableau& t, const Basis& basis, const CostRow& cost, CostRow* d) {
  *d = cost;
  for (int r = 0; r < t.rows(); ++r) {
    if (cost(basis(r)) != 0.0) {
      *d -= cost(basis(r)) * t.row(r);
    }
  }
}

// Simplex iterations over columns [0, allowed_cols); false only if the pivot guard trips.
bool iterate(Tableau& t, CostRow& d, Basis& basis, int allowed_cols) {
  const int rhs = static_cast<int>(t.cols()) - 1;
  for (int step = 0; step < kMaxPivots; ++step) {
    int col = -1;
    for (int j = 0; j < allowed_cols; ++j) {  // Bland: lowest index with negative reduced cost
      if (d(j) < -kCostTolerance) {
        col = j;
        break;
      }
    }
    if (col < 0) {
      return true;
    }
    int row = -1;
    double best = 0.0;
    for (int r = 0; r < t.rows(); ++r) {
      if (t(r, col) > kPivotTolerance) {
        const double ratio = t(r, rhs) / t(r, col);
        if (row < 0 || ratio < best - 1e-15 || (ratio <= best + 1e-15 && basis(r) < basis(row))) {
          row = r;
          best = ratio;
        }
      }
    }
    assert(row >= 0 && "bounded variables cannot be unbounded");
    if (row < 0) {
      return false;
    }
    pivot(t, d, basis, row, col);
  }
  return false;
}

}  // namespace

bool solve_bounded_lp(const LpMatrix& E, const LpVector& b, const LpVector& c, const LpVector& lo,
                      const LpVector& hi, LpVector* x) {
  const int m = static_cast<int>(E.rows());
  const int n = static_cast<int>(E.cols());
  assert(b.size() == m && c.size() == n && lo.size() == n && hi.size() == n);
  const int slack0 = n;
  const int art0 = 2 * n;
  const int rhs = 2 * n + m;
  Tableau t = Tableau::Zero(m + n, rhs + 1);
  Basis basis(m + n);
  const LpVector shifted_b = b - E * lo;
  for (int i = 0; i < m; ++i) {
    const double sign = shifted_b(i) < 0.0 ? -1.0 : 1.0;  // artificials need rhs >= 0
    t.row(i).head(n) = sign * E.row(i);
    t(i, art0 + i) = 1.0;
    t(i, rhs) = sign * shifted_b(i);
    basis(i) = art0 + i;
  }
  for (int j = 0; j < n; ++j) {
    t(m + j, j) = 1.0;
    t(m + j, slack0 + j) = 1.0;
    t(m + j, rhs) = hi(j) - lo(j);
    basis(m + j) = slack0 + j;
  }

  // Phase 1: minimize the sum of the artificials.
  CostRow cost = CostRow::Zero(rhs + 1);
  cost.segment(art0, m).setOnes();
  CostRow d(rhs + 1);
  price(t, basis, cost, &d);
  if (!iterate(t, d, basis, rhs) || -d(rhs) > kLpTolerance) {
    return false;
  }
  // Artificials still basic (at zero) are pivoted out; a row with no other entry is redundant
  // and keeps its artificial, which no later pivot can change.
  for (int r = 0; r < m; ++r) {
    if (basis(r) >= art0) {
      for (int j = 0; j < art0; ++j) {
        if (std::abs(t(r, j)) > 1e-9) {
          pivot(t, d, basis, r, j);
          break;
        }
      }
    }
  }

  // Phase 2: the real objective over the original and slack columns only.
  cost.setZero();
  cost.head(n) = c.transpose();
  price(t, basis, cost, &d);
  if (!iterate(t, d, basis, art0)) {
    return false;
  }
  LpVector y = LpVector::Zero(n);
  for (int r = 0; r < m + n; ++r) {
    if (basis(r) < n) {
      y(basis(r)) = t(r, rhs);
    }
  }
  *x = (lo + y).cwiseMax(lo).cwiseMin(hi);
  return true;
}

}  // namespace mavstack::allocation::detail
