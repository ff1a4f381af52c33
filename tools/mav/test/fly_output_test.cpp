// `mav fly`'s JSON and table: exact text, names escaped.
#include <gtest/gtest.h>

#include "fly_output.hpp"

namespace mavstack::tools {
namespace {
// One phase with errors (3, 4, 0) m at 1 s and (0, 0, 0) at 3 s: rms sqrt(12.5), max 5, 2 s.
std::vector<scenario::PhaseMetrics> one_phase(const std::string& name) {
  scenario::PhaseMetrics p;
  p.name = name;
  p.error.add(1'000'000'000ull, Eigen::Vector3d(3.0, 4.0, 0.0));
  p.error.add(3'000'000'000ull, Eigen::Vector3d::Zero());
  return {p};
}

// The scenario and phase names are JSON strings: a quote and a backslash are escaped (they were not).
TEST(FlyJson, ExactTextWithEscapedNames) {
  EXPECT_EQ(fly_json("say \"hi\" C:\\", false, one_phase("a\"b")),
            "{\"scenario\": \"say \\\"hi\\\" C:\\\\\", \"completed\": false, \"phases\": [{\"name\": \"a\\\"b\", "
            "\"rms_m\": 3.53553391, \"max_m\": 5, \"rms_axis_m\": [2.12132034, 2.82842712, 0], "
            "\"max_axis_m\": [3, 4, 0], \"duration_s\": 2, \"samples\": 2}]}\n");
  EXPECT_EQ(fly_json("s", true, {}), "{\"scenario\": \"s\", \"completed\": true, \"phases\": []}\n");
}

// The table: a header and one fixed-width line per phase.
TEST(FlyTable, HeaderAndOneLinePerPhase) {
  EXPECT_EQ(fly_table(one_phase("hover")),
            "phase         rms (m)    max (m)      rms x      rms y      rms z  time (s)\n"
            "hover          3.5355     5.0000     2.1213     2.8284     0.0000      2.00\n");
}
}  // namespace
}  // namespace mavstack::tools
