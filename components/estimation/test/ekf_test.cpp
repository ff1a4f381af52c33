#include <gtest/gtest.h>
#include "ekf_sim_harness.hpp"
namespace mavstack::estimation::test {
TEST(Debug, Print) {
  RunOptions o;
  o.duration_s = 10;
  o.manoeuvre = Manoeuvre::kCircle;
  o.sim.seed = 1019;
  const Flight run = fly(o);
  for (std::size_t i = 0; i < run.samples.size(); i += 250) {
    const auto& s = run.samples[i];
    std::printf("t %.3f mode %d ptrue %.3f %.3f %.3f pest %.3f %.3f %.3f  v %.3f nees %.1f bw %.4f ba %.3f %.3f %.3f\n",
      s.truth.stamp_ns*1e-9, (int)s.estimate.mode, s.truth.p_W.x(), s.truth.p_W.y(), s.truth.p_W.z(),
      s.estimate.p_W.x(), s.estimate.p_W.y(), s.estimate.p_W.z(), s.estimate.v_W.norm(), s.nees, s.estimate.b_w_B.norm(),
      s.estimate.b_a_B.x(), s.estimate.b_a_B.y(), s.estimate.b_a_B.z());
  }
  std::printf("fused %lu outl %lu samples %zu\n", run.stats.poses_fused, run.stats.poses_outliers, run.samples.size());
}
}
