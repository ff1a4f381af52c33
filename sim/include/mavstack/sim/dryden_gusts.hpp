#pragma once
// Wind gusts: Dryden turbulence (MIL-F-8785C), discretized exactly.

#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace mavstack::sim {

/// Gust velocity per W axis i as the output of the Dryden longitudinal shaping filter
///   H_i(s) = sigma_i sqrt(2 L_i / (pi V)) / (1 + (L_i / V) s)
/// driven by unit white noise (MIL-F-8785C; exact for the longitudinal component, used here in
/// place of the second-order lateral and vertical forms, which differ only above V / L). Its
/// exact discretization is a first-order Gauss-Markov process with stationary std sigma_i:
///   g[k+1] = a_i g[k] + sigma_i sqrt(1 - a_i^2) N(0, 1),   a_i = exp(-V dt / L_i).
/// Starts from a draw of the stationary distribution, so statistics hold from t = 0.
class DrydenGusts {
 public:
  /// sigma (m/s) >= 0, length_scale (m) > 0, airspeed (m/s) > 0, dt (s) > 0, checked by the
  /// config loader.
  DrydenGusts(const Eigen::Vector3d& sigma_m_s, const Eigen::Vector3d& length_scale_m,
              double airspeed_m_s, double dt_s, std::uint64_t seed);

  /// Advances one dt; returns the new gust velocity (m/s), W.
  const Eigen::Vector3d& update();
  const Eigen::Vector3d& gust_W() const { return gust_W_; }

 private:
  Eigen::Vector3d sigma_;
  Eigen::Vector3d a_;           // per-step correlation
  Eigen::Vector3d drive_gain_;  // sigma sqrt(1 - a^2)
  Eigen::Vector3d gust_W_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_;
};

}  // namespace mavstack::sim
