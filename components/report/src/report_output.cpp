#include "mavstack/report/report_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "mavstack/common/json_writer.hpp"

namespace mavstack::report {
namespace {
using json::JsonWriter;

constexpr const char* kNumber = "%.12g";  // every number of report.json unless noted

double seconds(std::uint64_t ns) { return static_cast<double>(ns) * 1e-9; }

void vec(JsonWriter& w, const Eigen::Vector3d& v) { w.numbers(v.data(), 3, kNumber); }

// An array whose elements after the first start a new line.
template <class T, class F>
void list(JsonWriter& w, const std::vector<T>& items, F item) {
  w.begin_array();
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) w.line_break("    ");
    item(w, items[i]);
  }
  w.end_array();
}

void phase_json(JsonWriter& w, const PhaseReport& p) {
  const ErrorStats& t = p.tracking;
  const ErrorStats& e = p.estimate;
  w.begin_object().key("name").string(p.name);
  w.key("start_s").number(seconds(p.start_ns), kNumber).key("end_s").number(seconds(p.end_ns), kNumber);
  w.key("duration_s").number(t.duration_s(), kNumber).key("samples").integer(t.samples);
  w.key("truth_samples").integer(p.truth_samples).key("expected_samples").number(p.expected_samples, "%.0f");
  w.key("rms_m").number(t.rms_m(), kNumber).key("max_m").number(t.max_m, kNumber);
  w.key("rms_axis_m");
  vec(w, t.rms_axis_m());
  w.key("max_axis_m");
  vec(w, t.max_axis_m);
  w.key("estimate_samples").integer(e.samples).key("estimate_rms_axis_m");
  vec(w, e.rms_axis_m());
  w.key("estimate_max_axis_m");
  vec(w, e.max_axis_m);
  w.end_object();
}

void topic_json(JsonWriter& w, const TopicReport& t) {
  w.begin_object().key("topic").string(t.topic).key("writer").string(t.writer).key("count").integer(t.count);
  w.key("first_stamp_s").number(seconds(t.first_stamp_ns), kNumber);
  w.key("last_stamp_s").number(seconds(t.last_stamp_ns), kNumber).key("rate_hz").number(t.rate_hz, kNumber);
  w.key("nominal_hz").number(t.nominal_hz, kNumber).key("rate_ratio").number(t.rate_ratio, kNumber);
  w.key("wall_rate_hz").number(t.wall_rate_hz, kNumber).key("numbered").boolean(t.numbered);
  w.key("first_seq").integer(t.first_seq).key("last_seq").integer(t.last_seq);
  w.key("missing_before_first").integer(t.missing_before_first).key("seq_gaps").integer(t.seq_gaps);
  w.key("lost_in_gaps").integer(t.lost_in_gaps).key("duplicates").integer(t.duplicates);
  w.key("writer_restarts").integer(t.writer_restarts).key("outages").begin_array();
  for (const auto& [from, to] : t.outages) {
    w.begin_array().number(seconds(from), kNumber).number(seconds(to), kNumber).end_array();
  }
  w.end_array().end_object();
}

void latency_json(JsonWriter& w, const LatencyReport& l) {
  const auto value = [&](const char* key, double v) {
    w.key(key);
    if (l.count) {
      w.number(v, "%.3f");
    } else {
      w.null();
    }
  };
  w.begin_object().key("hop").string(l.hop).key("count").integer(l.count);
  value("p50", l.p50_us);
  value("p99", l.p99_us);
  value("max", l.max_us);
  w.end_object();
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (const char c : s) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string row(const std::vector<std::string>& cells, const char* tag = "td") {
  std::string o = "<tr>";
  for (const std::string& c : cells) o += std::string("<") + tag + ">" + html_escape(c) + "</" + tag + ">";
  return o + "</tr>\n";
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string topic_name(const TopicReport& t) { return t.writer.empty() ? t.topic : t.topic + " [" + t.writer + "]"; }

std::vector<std::string> phase_cells(const PhaseReport& p) {
  const Eigen::Vector3d a = p.tracking.rms_axis_m(), e = p.estimate.rms_axis_m();
  return {p.name,
          fixed(seconds(p.start_ns), 3),
          fixed(seconds(p.end_ns), 3),
          std::to_string(p.tracking.samples),
          fixed(p.tracking.rms_m(), 4),
          fixed(p.tracking.max_m, 4),
          fixed(a.x(), 4),
          fixed(a.y(), 4),
          fixed(a.z(), 4),
          fixed(e.x(), 4),
          fixed(e.y(), 4),
          fixed(e.z(), 4)};
}

std::vector<std::string> topic_cells(const TopicReport& t) {
  return {topic_name(t),
          std::to_string(t.count),
          fixed(t.rate_hz, 2),
          fixed(t.nominal_hz, 1),
          fixed(t.wall_rate_hz, 2),
          t.numbered ? std::to_string(t.first_seq) : "-",
          t.numbered ? std::to_string(t.missing_before_first) : "-",
          t.numbered ? std::to_string(t.seq_gaps) : "-",
          t.numbered ? std::to_string(t.lost_in_gaps) : "-"};
}

std::vector<std::string> latency_cells(const LatencyReport& l) {
  return {l.hop, std::to_string(l.count), l.count ? fixed(l.p50_us, 1) : "-", l.count ? fixed(l.p99_us, 1) : "-",
          l.count ? fixed(l.max_us, 1) : "-"};
}

const std::vector<std::string> kPhaseHeader = {"phase", "start (s)", "end (s)", "samples",   "rms (m)",   "max (m)",
                                               "rms x", "rms y",     "rms z",   "est rms x", "est rms y", "est rms z"};
const std::vector<std::string> kTopicHeader = {"topic",     "count",          "rate (Hz)", "nominal",     "wall (Hz)",
                                               "first seq", "missing before", "gaps",      "lost in gaps"};
void counters_json(JsonWriter& w, const std::vector<std::pair<std::string, std::uint64_t>>& counters) {
  w.begin_object();
  for (const auto& [name, value] : counters) w.key(name).integer(value);
  w.end_object();
}

void component_json(JsonWriter& w, const ComponentReport& c) {
  w.begin_object().key("component").string(c.component).key("process").string(c.process);
  w.key("level").integer(static_cast<std::uint64_t>(c.level)).key("message").string(c.message);
  w.key("counters");
  counters_json(w, c.counters);
  w.key("rejections");
  counters_json(w, c.rejections);
  w.end_object();
}

// "imu_future 1, imu_duplicate 2", or "none".
std::string rejection_list(const ComponentReport& c) {
  std::string out;
  for (const auto& [name, value] : c.rejections) out += (out.empty() ? "" : ", ") + name + " " + std::to_string(value);
  return out.empty() ? "none" : out;
}

const std::vector<std::string> kLatencyHeader = {"hop", "count", "p50 (us)", "p99 (us)", "max (us)"};
}  // namespace

std::string to_json(const FlightReport& r, const std::vector<std::string>& plots) {
  const EstimatorReport& e = r.estimator;
  JsonWriter w;
  w.begin_object().key("file").string(r.file);
  w.line_break("  ").key("messages").integer(r.messages).key("undecodable").integer(r.undecodable);
  w.line_break("  ").key("phases");
  list(w, r.phases, phase_json);
  w.line_break("  ").key("overall");
  phase_json(w, r.overall);
  w.line_break("  ").key("estimator").begin_object().key("samples").integer(e.samples).key("within_3sigma");
  vec(w, e.within_3sigma);
  w.key("within_3sigma_all").number(e.within_3sigma_all, kNumber).key("degraded");
  list(w, e.degraded, [](JsonWriter& o, const DegradedInterval& d) {
    o.begin_object().key("from_s").number(seconds(d.from_ns), kNumber).key("to_s").number(seconds(d.to_ns), kNumber);
    o.key("error_at_end_m").number(d.error_at_end_m, kNumber).key("jump_after_m").number(d.jump_after_m, kNumber);
    o.end_object();
  });
  w.end_object();
  w.line_break("  ").key("topics");
  list(w, r.topics, topic_json);
  w.line_break("  ").key("latency_us");
  list(w, r.latency, latency_json);
  w.line_break("  ").key("rotors");
  list(w, r.rotors, [](JsonWriter& o, const RotorReport& rotor) {
    o.begin_object().key("rotor").integer(rotor.rotor).key("min_rad_s").number(rotor.min_rad_s, kNumber);
    o.key("max_rad_s").number(rotor.max_rad_s, kNumber).end_object();
  });
  w.line_break("  ").key("components");
  list(w, r.components, component_json);
  w.line_break("  ").key("plots").strings(plots);
  w.line_break("  ").key("warnings");
  list(w, r.warnings, [](JsonWriter& o, const std::string& warning) { o.string(warning); });
  w.end_object();
  return w.text() + "\n";
}

std::string to_html(const FlightReport& r, const std::vector<std::string>& plots) {
  std::string o =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>mav report: " + html_escape(r.file) +
      "</title>\n<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;margin-bottom:"
      "1.5em}td,th{border:1px solid #aaa;padding:2px 8px;text-align:right}td:first-child{text-align:left}"
      "img{max-width:100%}</style></head><body>\n<h1>Flight report</h1>\n<p>" +
      html_escape(r.file) + ": " + std::to_string(r.messages) + " messages</p>\n";
  if (!r.warnings.empty()) {
    o += "<ul>\n";
    for (const std::string& w : r.warnings) o += "<li>" + html_escape(w) + "</li>\n";
    o += "</ul>\n";
  }
  o += "<h2>Tracking (truth - reference) and estimation (estimate - truth) per phase (m)</h2>\n<table>\n" +
       row(kPhaseHeader, "th");
  for (const PhaseReport& p : r.phases) o += row(phase_cells(p));
  o += row(phase_cells(r.overall)) + "</table>\n";
  const EstimatorReport& e = r.estimator;
  o += "<h2>Estimator consistency</h2>\n<table>\n" + row({"samples", "within 3 sigma x", "y", "z", "all"}, "th") +
       row({std::to_string(e.samples), fixed(e.within_3sigma.x(), 4), fixed(e.within_3sigma.y(), 4),
            fixed(e.within_3sigma.z(), 4), fixed(e.within_3sigma_all, 4)}) +
       "</table>\n<h2>Topics</h2>\n<table>\n" + row(kTopicHeader, "th");
  for (const TopicReport& t : r.topics) o += row(topic_cells(t));
  o += "</table>\n<h2>Latency (publish to publish, wall clock)</h2>\n<table>\n" + row(kLatencyHeader, "th");
  for (const LatencyReport& l : r.latency) o += row(latency_cells(l));
  o += "</table>\n<h2>Rotor speeds (rad/s)</h2>\n<table>\n" + row({"rotor", "min", "max"}, "th");
  for (const RotorReport& w : r.rotors)
    o += row({std::to_string(w.rotor), fixed(w.min_rad_s, 1), fixed(w.max_rad_s, 1)});
  o += "</table>\n<h2>Input checks (each component's last status; rejected or dropped input in red)</h2>\n";
  for (const ComponentReport& c : r.components) {
    o += "<h3>" + html_escape(c.component) + " (" + html_escape(c.process) + ")" +
         (c.message.empty() ? std::string() : ": " + html_escape(c.message)) + "</h3>\n<table>\n" +
         row({"counter", "value"}, "th");
    for (const auto& counter : c.counters) {
      const std::string& name = counter.first;
      const std::uint64_t value = counter.second;
      const bool flagged = std::any_of(c.rejections.begin(), c.rejections.end(),
                                       [&](const auto& f) { return f.first == name; });
      const std::string style = flagged ? " style=\"color:#c00;font-weight:bold\"" : "";
      o += "<tr" + style + "><td>" + html_escape(name) + "</td><td>" + std::to_string(value) + "</td></tr>\n";
    }
    o += "</table>\n";
  }
  o += "<h2>Plots</h2>\n";
  for (const std::string& p : plots)
    o += "<p><img src=\"" + html_escape(p) + "\" alt=\"" + html_escape(p) + "\"></p>\n";
  return o + "</body></html>\n";
}

std::string to_text(const FlightReport& r) {
  std::string o;
  char line[512];
  std::snprintf(line, sizeof line, "%s: %llu messages\n", r.file.c_str(), static_cast<unsigned long long>(r.messages));
  o += line;
  std::snprintf(line, sizeof line, "\n%-12s %8s %9s %9s %9s %9s %9s %9s %9s %9s\n", "phase", "samples", "rms (m)",
                "max (m)", "rms x", "rms y", "rms z", "est x", "est y", "est z");
  o += line;
  const auto phase_line = [&](const PhaseReport& p) {
    const Eigen::Vector3d a = p.tracking.rms_axis_m(), e = p.estimate.rms_axis_m();
    std::snprintf(line, sizeof line, "%-12s %8llu %9.4f %9.4f %9.4f %9.4f %9.4f %9.4f %9.4f %9.4f\n", p.name.c_str(),
                  static_cast<unsigned long long>(p.tracking.samples), p.tracking.rms_m(), p.tracking.max_m, a.x(),
                  a.y(), a.z(), e.x(), e.y(), e.z());
    o += line;
  };
  for (const PhaseReport& p : r.phases) phase_line(p);
  phase_line(r.overall);
  const EstimatorReport& e = r.estimator;
  std::snprintf(line, sizeof line, "\nestimator: %llu samples, within 3 sigma x %.4f y %.4f z %.4f all %.4f\n",
                static_cast<unsigned long long>(e.samples), e.within_3sigma.x(), e.within_3sigma.y(),
                e.within_3sigma.z(), e.within_3sigma_all);
  o += line;
  std::snprintf(line, sizeof line, "\n%-44s %8s %9s %8s %9s %9s %9s %6s %9s\n", "topic", "count", "rate (Hz)",
                "nominal", "wall (Hz)", "first seq", "missing", "gaps", "lost");
  o += line;
  for (const TopicReport& t : r.topics) {
    const std::vector<std::string> c = topic_cells(t);
    std::snprintf(line, sizeof line, "%-44s %8s %9s %8s %9s %9s %9s %6s %9s\n", c[0].c_str(), c[1].c_str(),
                  c[2].c_str(), c[3].c_str(), c[4].c_str(), c[5].c_str(), c[6].c_str(), c[7].c_str(), c[8].c_str());
    o += line;
  }
  std::snprintf(line, sizeof line, "\n%-44s %8s %10s %10s %10s\n", "latency (us)", "count", "p50", "p99", "max");
  o += line;
  for (const LatencyReport& l : r.latency) {
    std::snprintf(line, sizeof line, "%-44s %8llu %10.1f %10.1f %10.1f\n", l.hop.c_str(),
                  static_cast<unsigned long long>(l.count), l.p50_us, l.p99_us, l.max_us);
    o += line;
  }
  if (!r.components.empty()) {
    std::snprintf(line, sizeof line, "\n%-24s %5s  %s\n", "component", "level", "rejected or dropped input (last status)");
    o += line;
    for (const ComponentReport& c : r.components) {
      const std::string list = rejection_list(c);
      std::snprintf(line, sizeof line, "%-24s %5d  %s%s\n", c.component.c_str(), c.level,
                    c.rejections.empty() ? "" : "! ", list.c_str());
      o += line;
    }
  }
  if (!r.rotors.empty()) {
    o += "\nrotor speeds (rad/s):";
    for (const RotorReport& w : r.rotors) {
      std::snprintf(line, sizeof line, "  %d: %.1f..%.1f", w.rotor, w.min_rad_s, w.max_rad_s);
      o += line;
    }
    o += "\n";
  }
  return o;
}
}  // namespace mavstack::report
