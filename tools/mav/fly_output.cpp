#include "fly_output.hpp"

#include <cstdio>

#include "mavstack/common/json_writer.hpp"

namespace mavstack::tools {
std::string fly_json(const std::string& scenario, bool completed, const std::vector<scenario::PhaseMetrics>& phases) {
  json::JsonWriter w;
  w.begin_object().key("scenario").string(scenario).key("completed").boolean(completed).key("phases").begin_array();
  for (const scenario::PhaseMetrics& p : phases) {
    const ErrorStats& s = p.error;
    const Eigen::Vector3d rms = s.rms_axis_m();
    w.begin_object().key("name").string(p.name);
    w.key("rms_m").number(s.rms_m(), "%.9g").key("max_m").number(s.max_m, "%.9g");
    w.key("rms_axis_m").numbers(rms.data(), 3, "%.9g").key("max_axis_m").numbers(s.max_axis_m.data(), 3, "%.9g");
    w.key("duration_s").number(s.duration_s(), "%.6g").key("samples").integer(s.samples).end_object();
  }
  w.end_array().end_object();
  return w.text() + "\n";
}

std::string fly_table(const std::vector<scenario::PhaseMetrics>& phases) {
  char line[256];
  std::snprintf(line, sizeof line, "%-10s %10s %10s %10s %10s %10s %9s\n", "phase", "rms (m)", "max (m)", "rms x",
                "rms y", "rms z", "time (s)");
  std::string o = line;
  for (const scenario::PhaseMetrics& p : phases) {
    const ErrorStats& s = p.error;
    const Eigen::Vector3d a = s.rms_axis_m();
    std::snprintf(line, sizeof line, "%-10s %10.4f %10.4f %10.4f %10.4f %10.4f %9.2f\n", p.name.c_str(), s.rms_m(),
                  s.max_m, a.x(), a.y(), a.z(), s.duration_s());
    o += line;
  }
  return o;
}

std::string fly_log_lines(const std::vector<scenario::PhaseMetrics>& phases) {
  std::string o;
  char line[256];
  for (const scenario::PhaseMetrics& p : phases) {
    const ErrorStats& s = p.error;
    const Eigen::Vector3d a = s.rms_axis_m();
    std::snprintf(line, sizeof line, "[info] [fly] %-10s rms %.4f m  max %.4f m  (x %.4f, y %.4f, z %.4f)  %.2f s\n",
                  p.name.c_str(), s.rms_m(), s.max_m, a.x(), a.y(), a.z(), s.duration_s());
    o += line;
  }
  return o;
}
}  // namespace mavstack::tools
