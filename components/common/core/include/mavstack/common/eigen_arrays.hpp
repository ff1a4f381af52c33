#pragma once
// std::array fields of generated messages <-> Eigen, for node conversions. Quaternions are [w, x, y, z]
// in messages (IDL convention of this stack), Eigen stores them as (x, y, z, w): convert only here.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>

namespace mavstack {
template <std::size_t N>
Eigen::Matrix<double, static_cast<int>(N), 1> to_eigen(const std::array<double, N>& a) {
  return Eigen::Map<const Eigen::Matrix<double, static_cast<int>(N), 1>>(a.data());
}

template <std::size_t N, class Derived>
std::array<double, N> to_array(const Eigen::MatrixBase<Derived>& v) {
  static_assert(Derived::SizeAtCompileTime == static_cast<int>(N), "size mismatch");
  std::array<double, N> a{};
  Eigen::Map<Eigen::Matrix<double, static_cast<int>(N), 1>>(a.data()) = v;
  return a;
}

inline Eigen::Quaterniond to_quaternion(const std::array<double, 4>& wxyz) {
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
}

inline std::array<double, 4> to_array(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
}  // namespace mavstack
