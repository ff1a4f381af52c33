#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <unordered_map>

#include "mavstack/report/report_output.hpp"

namespace mavstack::report {
namespace {
void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
}

// Appends the columns as "%.9g" fields and a newline.
void append_row(std::string* out, std::initializer_list<double> values) {
  char buf[32];
  for (const double v : values) {
    std::snprintf(buf, sizeof buf, "%.9g ", v);
    *out += buf;
  }
  out->back() = '\n';
}

double seconds(std::uint64_t ns) { return static_cast<double>(ns) * 1e-9; }

std::string preamble(const std::string& image, const std::string& title) {
  return "set terminal pngcairo size 1000,600 noenhanced font ',10'\nset output '" + image + "'\nplot_title = '" +
         title + "'\nset title plot_title\nset grid\nset key outside right top\n";
}

// Dashed lines at the phase starts, so that the time plots read against the scenario.
std::string phase_marks(const FlightReport& report) {
  std::string o;
  for (const PhaseReport& p : report.phases) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "set arrow from %.6f, graph 0 to %.6f, graph 1 nohead dt 2 lc 'black'\n",
                  seconds(p.start_ns), seconds(p.start_ns));
    o += buf;
  }
  return o;
}

// Three stacked panels (x, y, z) under one title; `lines(axis)` gives the plot clauses of one panel.
template <class F>
std::string per_axis(const std::string& unit, F lines) {
  std::string o = "unset title\nset multiplot layout 3,1 title plot_title\n";
  const char* axes[] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    if (a == 2) o += "set xlabel 't (s)'\n";
    o += "set ylabel '" + std::string(axes[a]) + " (" + unit + ")'\nplot " + lines(a) + "\n";
  }
  return o + "unset multiplot\n";
}

std::string column(int c) { return std::to_string(c); }
}  // namespace

std::vector<PlotFile> write_plot_inputs(const Recording& rec, const FlightReport& report, const std::string& dir,
                                        std::size_t decimation) {
  if (decimation == 0) decimation = 1;
  const std::string marks = phase_marks(report);
  std::vector<PlotFile> plots;
  const auto add = [&](const std::string& name, const std::string& title, const std::string& body) {
    write_file(dir + "/" + name + ".gp", preamble(name + ".png", title) + body);
    plots.push_back({name + ".png", name + ".gp", title});
  };

  // tracking.dat: t, p_ref (2-4), p (5-7), v_ref (8-10), v (11-13), p - p_ref (14-16).
  std::unordered_map<std::uint64_t, std::size_t> reference_at;
  for (std::size_t i = 0; i < rec.reference.size(); ++i) reference_at.emplace(rec.reference[i].stamp_ns, i);
  std::string tracking;
  std::size_t paired = 0;
  for (const TruthSample& t : rec.truth) {
    const auto it = reference_at.find(t.stamp_ns);
    if (it == reference_at.end() || paired++ % decimation != 0) continue;
    const ReferenceSample& r = rec.reference[it->second];
    const Eigen::Vector3d e = t.p_W - r.p_ref_W;
    append_row(&tracking,
               {seconds(t.stamp_ns), r.p_ref_W.x(), r.p_ref_W.y(), r.p_ref_W.z(), t.p_W.x(), t.p_W.y(), t.p_W.z(),
                r.v_ref_W.x(), r.v_ref_W.y(), r.v_ref_W.z(), t.v_W.x(), t.v_W.y(), t.v_W.z(), e.x(), e.y(), e.z()});
  }
  if (!tracking.empty()) {
    write_file(dir + "/tracking.dat", tracking);
    add("top_view", "Top view: reference (desired) and truth (actual)",
        "set size ratio -1\nset xlabel 'x (m)'\nset ylabel 'y (m)'\n"
        "plot 'tracking.dat' using 2:3 with lines title 'reference', '' using 5:6 with lines title 'truth'\n");
    const auto versus = [](int reference_column, int truth_column) {
      return [=](int a) {
        return "'tracking.dat' using 1:" + column(reference_column + a) +
               " with lines title 'reference', '' using 1:" + column(truth_column + a) + " with lines title 'truth'";
      };
    };
    add("position", "Position: reference and truth", marks + per_axis("m", versus(2, 5)));
    add("velocity", "Velocity: reference and truth", marks + per_axis("m/s", versus(8, 11)));
    add("tracking_error", "Tracking error: truth - reference",
        marks +
            "set xlabel 't (s)'\nset ylabel 'error (m)'\nplot 'tracking.dat' using 1:14 with lines title 'x', "
            "'' using 1:15 with lines title 'y', '' using 1:16 with lines title 'z'\n");
  }

  // rotors.dat: t, one column per rotor (true speeds).
  std::string rotors;
  int rotor_count = 0;
  for (std::size_t i = 0; i < rec.truth.size(); i += decimation) {
    const TruthSample& t = rec.truth[i];
    rotor_count = std::max(rotor_count, t.rotor_count);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", seconds(t.stamp_ns));
    rotors += buf;
    for (int r = 0; r < rotor_count; ++r) {
      std::snprintf(buf, sizeof buf, " %.9g",
                    r < t.rotor_count ? t.rotor_speed_rad_s[static_cast<std::size_t>(r)] : NAN);
      rotors += buf;
    }
    rotors += '\n';
  }
  if (rotor_count > 0) {
    write_file(dir + "/rotors.dat", rotors);
    add("rotor_speeds", "Rotor speeds (truth)",
        marks + "set xlabel 't (s)'\nset ylabel 'rotor speed (rad/s)'\nplot for [i=2:" + column(rotor_count + 1) +
            "] 'rotors.dat' using 1:i with lines title sprintf('rotor %d', i-1)\n");
  }

  // estimator.dat: t, estimate - truth (2-4), 3 sigma (5-7); only where the estimator reports ok.
  std::unordered_map<std::uint64_t, std::size_t> truth_at;
  for (std::size_t i = 0; i < rec.truth.size(); ++i) truth_at.emplace(rec.truth[i].stamp_ns, i);
  std::string estimator;
  paired = 0;
  for (const StateSample& s : rec.state) {
    const auto it = truth_at.find(s.stamp_ns);
    if (!s.ok || it == truth_at.end() || paired++ % decimation != 0) continue;
    const Eigen::Vector3d e = s.p_W - rec.truth[it->second].p_W;
    const Eigen::Vector3d bound = 3.0 * s.var_p_W.cwiseMax(0.0).cwiseSqrt();
    append_row(&estimator, {seconds(s.stamp_ns), e.x(), e.y(), e.z(), bound.x(), bound.y(), bound.z()});
  }
  if (!estimator.empty()) {
    write_file(dir + "/estimator.dat", estimator);
    add("estimator_error", "Estimator error (estimate - truth) and its 3-sigma bound",
        marks + per_axis("m", [](int a) {
          const std::string e = column(2 + a), s = column(5 + a);
          return "'estimator.dat' using 1:" + e + " with lines title 'error', '' using 1:" + s +
                 " with lines dt 2 lc 'red' title '+3 sigma', '' using 1:(-$" + s +
                 ") with lines dt 2 lc 'red' title '-3 sigma'";
        }));
  }
  return plots;
}
}  // namespace mavstack::report
