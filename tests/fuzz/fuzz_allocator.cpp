// libFuzzer harness: control allocation (Allocator::set_failed_rotors, allocate; Eq. 17) of every vehicle
// in deploy/vehicles. Bytes: vehicle, failure mask (bit i: rotor i + 1 lost), then either an arbitrary
// request u_i (4 numbers, fuzz_input.hpp) or, with the mode byte odd, an attainable one built from one
// n^2 per working rotor within [n_min^2, n_max^2]. Asserted: n finite, 0 for a failed rotor, in
// [n_min, n_max] otherwise; n^2 = n * n; achieved = diag(k) A n^2 (Eq. 18); a request that was not
// saturated is met; an attainable request is met (A n^2 = u_i), whatever the failure set.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "fuzz_input.hpp"
#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/allocation/allocator.hpp"
#include "mavstack/allocation/geometry_registry.hpp"

namespace {
using namespace mavstack::allocation;

struct Vehicle {
  std::string file;
  AllocationSetup setup;
  std::unique_ptr<Allocator> allocator;
};

std::vector<Vehicle>& vehicles() {
  static std::vector<Vehicle> list;
  return list;
}

// Tolerance on axis i of u_i: relative to the largest that axis can be (every rotor at n_max).
Eigen::Vector4d axis_scale(const Allocator& a) {
  const double n2 = a.parameters().rotor_speed_max_rad_s * a.parameters().rotor_speed_max_rad_s;
  return a.parameters().k.cwiseProduct(a.allocation_matrix().cwiseAbs().rowwise().sum()) * n2;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(MAVSTACK_FUZZ_DEPLOY_DIR "/vehicles")) {
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  GeometryRegistry registry;
  register_builtin_geometries(registry);
  for (const std::string& f : files) {
    Vehicle v;
    v.file = f;
    v.setup = load_allocation_file(f, &registry);
    v.allocator = std::make_unique<Allocator>(make_allocator(v.setup));
    vehicles().push_back(std::move(v));
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mavstack::fuzz::Input in(data, size);
  Vehicle& v = vehicles()[in.byte() % vehicles().size()];
  Allocator& allocator = *v.allocator;
  const int count = allocator.rotor_count();
  const std::uint8_t mask = in.byte();
  std::vector<bool> failed(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) failed[static_cast<std::size_t>(i)] = (mask & (1U << i)) != 0U;
  allocator.set_failed_rotors(failed);

  const AllocatorParameters& p = allocator.parameters();
  const double n_max = p.rotor_speed_max_rad_s, n_min = p.rotor_speed_min_rad_s;
  Eigen::Vector4d u_i;
  const bool attainable = (in.byte() & 1U) != 0U;
  if (attainable) {
    RotorVector n2 = RotorVector::Zero(count);
    for (int i = 0; i < count; ++i) {
      if (!failed[static_cast<std::size_t>(i)]) n2(i) = n_min * n_min + (n_max * n_max - n_min * n_min) * in.byte() / 255.0;
    }
    u_i = allocator.request_from(n2);
  } else {
    for (int axis = 0; axis < 4; ++axis) u_i(axis) = in.number();
  }

  const AllocationResult r = allocator.allocate(u_i);
  MAVSTACK_FUZZ_CHECK(r.rotor_speeds_rad_s.size() == count && r.rotor_speeds_squared.size() == count, "size");
  for (int i = 0; i < count; ++i) {
    const double n = r.rotor_speeds_rad_s(i);
    MAVSTACK_FUZZ_CHECK(std::isfinite(n), "%s: rotor %d: n = %g", v.file.c_str(), i + 1, n);
    if (failed[static_cast<std::size_t>(i)]) {
      MAVSTACK_FUZZ_CHECK(n == 0.0, "%s: failed rotor %d turns at %g", v.file.c_str(), i + 1, n);
    } else {
      MAVSTACK_FUZZ_CHECK(n >= n_min && n <= n_max, "%s: rotor %d: n = %.17g outside [%g, %g]", v.file.c_str(), i + 1, n,
                          n_min, n_max);
    }
    const double n2 = r.rotor_speeds_squared(i);
    MAVSTACK_FUZZ_CHECK(std::abs(n2 - n * n) <= 1e-9 * n_max * n_max, "rotor %d: n^2 = %.17g, n = %.17g", i + 1, n2, n);
  }
  const Eigen::Vector4d scale = axis_scale(allocator);
  const Eigen::Vector4d forward = allocator.request_from(r.rotor_speeds_squared);
  MAVSTACK_FUZZ_CHECK(r.achieved.allFinite(), "achieved not finite");
  for (int axis = 0; axis < 4; ++axis) {
    MAVSTACK_FUZZ_CHECK(std::abs(r.achieved(axis) - forward(axis)) <= 1e-9 * scale(axis),
                        "axis %d: achieved %.17g, but diag(k) A n^2 = %.17g", axis, r.achieved(axis), forward(axis));
    if (!r.saturated || attainable) {
      MAVSTACK_FUZZ_CHECK(std::abs(r.achieved(axis) - u_i(axis)) <= 1e-6 * scale(axis),
                          "%s, failed mask 0x%x: axis %d: asked %.17g, achieved %.17g (%s, saturated %d, modified %u)",
                          v.file.c_str(), mask, axis, u_i(axis), r.achieved(axis),
                          attainable ? "attainable" : "not saturated", r.saturated, r.modified);
    }
  }
  if (!u_i.allFinite()) MAVSTACK_FUZZ_CHECK(r.saturated, "a non-finite request is not marked saturated");
  return 0;
}
