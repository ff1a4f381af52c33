#include "mavstack/sim/dryden_gusts.hpp"

#include <cmath>

#include "mavstack/sim/sensor_models.hpp"

namespace mavstack::sim {

DrydenGusts::DrydenGusts(const Eigen::Vector3d& sigma_m_s, const Eigen::Vector3d& length_scale_m,
                         double airspeed_m_s, double dt_s, std::uint64_t seed)
    : sigma_(sigma_m_s), rng_(make_noise_generator(seed, 0)) {
  for (int i = 0; i < 3; ++i) {
    a_[i] = std::exp(-airspeed_m_s * dt_s / length_scale_m[i]);
    drive_gain_[i] = sigma_[i] * std::sqrt(1.0 - a_[i] * a_[i]);
  }
  gust_W_ = sigma_.cwiseProduct(normal3(rng_, normal_));  // stationary start
}

const Eigen::Vector3d& DrydenGusts::update() {
  gust_W_ = a_.cwiseProduct(gust_W_) + drive_gain_.cwiseProduct(normal3(rng_, normal_));
  return gust_W_;
}

}  // namespace mavstack::sim
