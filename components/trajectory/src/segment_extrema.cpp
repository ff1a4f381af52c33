#include "mavstack/trajectory/segment_extrema.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include "mavstack/trajectory/piecewise_polynomial.hpp"

namespace mavstack::trajectory {
namespace {
constexpr int kMaxCoefficients = 13;
constexpr int kMaxDepth = 48;
using Bernstein = std::array<double, kMaxCoefficients>;

double hull_bound(const Bernstein& b, int m) {
  double u = 0.0;
  for (int i = 0; i <= m; ++i) u = std::max(u, std::abs(b[static_cast<std::size_t>(i)]));
  return u;
}
}  // namespace

double max_abs_derivative(const double* c, int count, double duration_s, int n, double rel_tol) {
  assert(count <= kMaxCoefficients && n >= 0 && duration_s > 0.0);
  const int m = count - 1 - n;  // degree of the derivative
  if (m < 0) return 0.0;
  // Derivative of g(tau) = p(T tau) on [0, 1]: monomial coefficients, then d^n p/dt^n = T^-n g^(n).
  std::array<double, kMaxCoefficients> mono{};
  double tk = std::pow(duration_s, n);
  for (int k = n; k < count; ++k, tk *= duration_s) {
    double f = 1.0;
    for (int i = 0; i < n; ++i) f *= static_cast<double>(k - i);
    mono[static_cast<std::size_t>(k - n)] = c[k] * tk * f;
  }
  const double inv_tn = std::pow(duration_s, -n);
  // Monomial to Bernstein: beta_i = sum_{j <= i} C(i, j) / C(m, j) b_j.
  Bernstein beta{};
  for (int i = 0; i <= m; ++i) {
    double sum = 0.0, cij = 1.0, cmj = 1.0;  // C(i, j), C(m, j)
    for (int j = 0; j <= i; ++j) {
      sum += cij / cmj * mono[static_cast<std::size_t>(j)];
      cij = cij * (i - j) / (j + 1);
      cmj = cmj * (m - j) / (j + 1);
    }
    beta[static_cast<std::size_t>(i)] = sum;
  }
  // A grid start makes the lower bound good at once, so most subintervals are pruned immediately.
  double lower = 0.0;
  constexpr int kGrid = 16;
  for (int s = 0; s <= kGrid; ++s) {
    const double tau = static_cast<double>(s) / kGrid;
    double acc = 0.0;
    for (int k = m; k >= 0; --k) acc = acc * tau + mono[static_cast<std::size_t>(k)];
    lower = std::max(lower, std::abs(acc));
  }
  struct Item {
    Bernstein b;
    int depth;
  };
  std::array<Item, 2 * kMaxDepth + 2> stack;
  int top = 0;
  stack[static_cast<std::size_t>(top++)] = Item{beta, 0};
  double upper = 0.0;
  while (top > 0) {
    const Item it = stack[static_cast<std::size_t>(--top)];
    const double u = hull_bound(it.b, m);
    lower = std::max({lower, std::abs(it.b[0]), std::abs(it.b[static_cast<std::size_t>(m)])});
    if (u <= lower * (1.0 + rel_tol) + 1e-300 || it.depth >= kMaxDepth) {
      upper = std::max(upper, u);
      continue;
    }
    // de Casteljau at 1/2: left half from the first, right half from the last entries of each row.
    Item left{{}, it.depth + 1}, right{{}, it.depth + 1};
    Bernstein work = it.b;
    for (int r = 0; r <= m; ++r) {
      left.b[static_cast<std::size_t>(r)] = work[0];
      right.b[static_cast<std::size_t>(m - r)] = work[static_cast<std::size_t>(m - r)];
      for (int i = 0; i < m - r; ++i) work[static_cast<std::size_t>(i)] = 0.5 * (work[static_cast<std::size_t>(i)] + work[static_cast<std::size_t>(i) + 1]);
    }
    stack[static_cast<std::size_t>(top++)] = right;
    stack[static_cast<std::size_t>(top++)] = left;
  }
  // Discarded intervals bounded by at most lower (1 + tol); upper is their maximum, never below the truth.
  return std::max(upper, lower) * inv_tn;
}

double max_abs_derivative(const Segment& segment, int axis, int n, double rel_tol, double offset) {
  std::array<double, kMaxCoefficients> row{};
  const int count = static_cast<int>(segment.coefficients.cols());
  assert(count <= kMaxCoefficients);
  for (int k = 0; k < count; ++k) row[static_cast<std::size_t>(k)] = segment.coefficients(axis, k);
  row[0] -= offset;
  return max_abs_derivative(row.data(), count, segment.duration_s, n, rel_tol);
}
}  // namespace mavstack::trajectory
