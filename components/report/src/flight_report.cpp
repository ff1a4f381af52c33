#include "mavstack/report/flight_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

#include "mavstack/common/latency_stats.hpp"
#include "mavstack/common/sample_gate.hpp"

namespace mavstack::report {
namespace {
constexpr char kTruthTopic[] = "mavstack/ground_truth";
// A periodic topic is silent when two consecutive stamps are further apart than this many periods, and at
// least kMinOutageS (a 1 kHz topic descheduled for a few ms is not an outage).
constexpr double kOutagePeriods = 10.0;
constexpr double kMinOutageS = 0.05;
constexpr std::uint64_t kRestartDrop = 64;  // sequence numbers

double rate_over(std::uint64_t count, std::uint64_t first_ns, std::uint64_t last_ns) {
  return count >= 2 && last_ns > first_ns
             ? static_cast<double>(count - 1) / (static_cast<double>(last_ns - first_ns) * 1e-9)
             : 0.0;
}

// The phase a stamp falls in, or -1: windows [start, end), the first match wins as in `mav fly`.
int phase_of(const std::vector<PhaseReport>& phases, std::uint64_t stamp) {
  for (std::size_t i = 0; i < phases.size(); ++i) {
    if (stamp >= phases[i].start_ns && stamp < phases[i].end_ns) return static_cast<int>(i);
  }
  return -1;
}

template <class Sample>
std::unordered_map<std::uint64_t, std::size_t> index_by_stamp(const std::vector<Sample>& samples) {
  std::unordered_map<std::uint64_t, std::size_t> index;
  index.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) index.emplace(samples[i].stamp_ns, i);  // first one wins
  return index;
}

TopicReport topic_report(const Stream& stream, const NominalRates& nominal_hz) {
  TopicReport t;
  t.topic = stream.topic;
  t.writer = stream.writer;
  t.count = stream.messages.size();
  if (auto it = nominal_hz.find(stream.topic); it != nominal_hz.end()) t.nominal_hz = it->second;
  if (stream.messages.empty()) return t;
  std::uint64_t first_log = std::numeric_limits<std::uint64_t>::max(), last_log = 0;
  t.first_stamp_ns = std::numeric_limits<std::uint64_t>::max();
  for (const MessageMeta& m : stream.messages) {
    t.first_stamp_ns = std::min(t.first_stamp_ns, m.stamp_ns);
    t.last_stamp_ns = std::max(t.last_stamp_ns, m.stamp_ns);
    first_log = std::min(first_log, m.log_time_ns);
    last_log = std::max(last_log, m.log_time_ns);
  }
  t.rate_hz = rate_over(t.count, t.first_stamp_ns, t.last_stamp_ns);
  t.rate_ratio = t.nominal_hz > 0.0 ? t.rate_hz / t.nominal_hz : 0.0;
  t.wall_rate_hz = rate_over(t.count, first_log, last_log);
  if (t.nominal_hz > 0.0) {
    // Silences: a writer gone (a killed component until its respawn) or a stalled one.
    std::vector<std::uint64_t> stamps;
    stamps.reserve(stream.messages.size());
    for (const MessageMeta& m : stream.messages) stamps.push_back(m.stamp_ns);
    std::sort(stamps.begin(), stamps.end());
    const auto min_gap = static_cast<std::uint64_t>(std::max(kOutagePeriods / t.nominal_hz, kMinOutageS) * 1e9);
    for (std::size_t i = 1; i < stamps.size(); ++i) {
      if (stamps[i] - stamps[i - 1] > min_gap) t.outages.emplace_back(stamps[i - 1], stamps[i]);
    }
  }
  // One life per start of the writer: in receive order, a respawned writer numbers from 1 again (its first
  // samples may be missed while it is discovered): a drop by more than any reordering on the way. The
  // numbers are analysed per life, sorted and distinct (reordering is no loss).
  std::vector<const MessageMeta*> order;
  for (const MessageMeta& m : stream.messages) {
    if (m.seq != 0) order.push_back(&m);
  }
  t.numbered = !order.empty();
  if (!t.numbered) return t;
  std::stable_sort(order.begin(), order.end(),
                   [](const MessageMeta* a, const MessageMeta* b) { return a->log_time_ns < b->log_time_ns; });
  std::vector<std::vector<std::uint64_t>> lives(1);
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (i > 0 && order[i]->seq + kRestartDrop < order[i - 1]->seq) lives.emplace_back();
    lives.back().push_back(order[i]->seq);
  }
  t.writer_restarts = lives.size() - 1;
  for (std::size_t l = 0; l < lives.size(); ++l) {
    std::vector<std::uint64_t>& seqs = lives[l];
    std::sort(seqs.begin(), seqs.end());
    const auto distinct_end = std::unique(seqs.begin(), seqs.end());
    t.duplicates += static_cast<std::uint64_t>(seqs.end() - distinct_end);
    seqs.erase(distinct_end, seqs.end());
    if (l == 0) {
      t.first_seq = seqs.front();
      t.missing_before_first = t.first_seq - 1;
    }
    t.last_seq = seqs.back();
    for (std::size_t i = 1; i < seqs.size(); ++i) {
      if (seqs[i] > seqs[i - 1] + 1) {
        ++t.seq_gaps;
        t.lost_in_gaps += seqs[i] - seqs[i - 1] - 1;
      }
    }
  }
  return t;
}

LatencyReport latency_report(const std::string& hop, const std::vector<ChainSample>& from,
                             const std::vector<ChainSample>& to) {
  std::unordered_map<std::uint64_t, std::uint64_t> published;  // IMU stamp -> first publish time
  published.reserve(from.size());
  for (const ChainSample& s : from) published.emplace(s.imu_stamp_ns, s.publish_time_ns);
  LatencyStats us(to.size() + 1);
  for (const ChainSample& s : to) {
    const auto it = published.find(s.imu_stamp_ns);
    if (it == published.end()) continue;
    // Signed: a hop triggered by something else (e.g. a rate loop on IMU) can publish before its input.
    us.add((static_cast<double>(s.publish_time_ns) - static_cast<double>(it->second)) * 1e-3);
    published.erase(it);  // one answer per IMU sample: a repeated output is not a second latency
  }
  const LatencySummary summary = us.summary();
  LatencyReport r;
  r.hop = hop;
  r.count = summary.count;
  r.p50_us = summary.p50;
  r.p99_us = summary.p99;
  r.max_us = summary.max;
  return r;
}
}  // namespace

const std::vector<std::string>& latency_hops() {
  static const std::vector<std::string> hops = {"imu->vehicle_state", "vehicle_state->rate_thrust_command",
                                                "rate_thrust_command->angular_accel_thrust",
                                                "angular_accel_thrust->rotor_command", "end_to_end"};
  return hops;
}

FlightReport analyze(const Recording& rec, const NominalRates& nominal_hz) {
  FlightReport r;
  r.file = rec.file;
  r.messages = rec.messages;
  r.undecodable = rec.undecodable;
  if (rec.undecodable > 0) r.warnings.push_back(std::to_string(rec.undecodable) + " messages did not decode");
  if (rec.truth.empty()) r.warnings.push_back("no ground_truth samples: no tracking or estimation errors");

  // Phases are numbered from 0 without holes: a hole is a lost flight_phase message, and that phase's
  // samples count for no phase.
  std::string lost_phases;
  for (std::size_t i = 0, expected = 0; i < rec.phases.size(); ++i, ++expected) {
    for (; expected < static_cast<std::size_t>(rec.phases[i].index); ++expected)
      lost_phases += " " + std::to_string(expected);
  }
  if (!lost_phases.empty()) r.warnings.push_back("flight_phase messages missing for phase indices" + lost_phases);
  for (const PhaseWindow& w : rec.phases) {
    PhaseReport p;
    p.name = w.name;
    p.start_ns = w.start_ns;
    p.end_ns = w.end_ns;
    r.phases.push_back(p);
  }
  if (r.phases.empty()) {
    r.warnings.push_back("no flight_phase messages: the whole recording is one phase 'all'");
    PhaseReport all;
    all.name = "all";
    if (!rec.truth.empty()) {
      all.start_ns = rec.truth.front().stamp_ns;
      all.end_ns = rec.truth.back().stamp_ns + 1;
    }
    r.phases.push_back(all);
  }
  r.overall.name = "overall";
  r.overall.start_ns = std::numeric_limits<std::uint64_t>::max();
  for (const PhaseReport& p : r.phases) {
    r.overall.start_ns = std::min(r.overall.start_ns, p.start_ns);
    r.overall.end_ns = std::max(r.overall.end_ns, p.end_ns);
  }
  const auto truth_rate = nominal_hz.find(kTruthTopic);
  const double truth_hz = truth_rate != nominal_hz.end() ? truth_rate->second : 0.0;
  for (PhaseReport& p : r.phases) {
    p.expected_samples = p.end_ns > p.start_ns ? static_cast<double>(p.end_ns - p.start_ns) * 1e-9 * truth_hz : 0.0;
    r.overall.expected_samples += p.expected_samples;
  }

  // Tracking: truth against the reference the controller flew at the same stamp.
  if (rec.reference.empty()) r.warnings.push_back("no controller_reference messages: no tracking errors");
  const auto reference_at = index_by_stamp(rec.reference);
  for (const TruthSample& t : rec.truth) {
    const int i = phase_of(r.phases, t.stamp_ns);
    if (i < 0) continue;
    PhaseReport& p = r.phases[static_cast<std::size_t>(i)];
    ++p.truth_samples;
    ++r.overall.truth_samples;
    const auto ref = reference_at.find(t.stamp_ns);
    if (ref == reference_at.end()) continue;
    const Eigen::Vector3d e = t.p_W - rec.reference[ref->second].p_ref_W;
    p.tracking.add(t.stamp_ns, e);
    r.overall.tracking.add(t.stamp_ns, e);
  }

  // Estimation: the estimate where the estimator claims to track, against the truth at the same stamp.
  const auto truth_at = index_by_stamp(rec.truth);
  std::uint64_t within[4] = {0, 0, 0, 0};
  for (const StateSample& s : rec.state) {
    if (!s.ok) continue;
    const auto t = truth_at.find(s.stamp_ns);
    if (t == truth_at.end()) continue;
    const Eigen::Vector3d e = s.p_W - rec.truth[t->second].p_W;
    bool all = true;
    for (int a = 0; a < 3; ++a) {
      // A negative or NaN variance counts as outside: the filter's claim is not credible there.
      const bool in = s.var_p_W[a] >= 0.0 && std::abs(e[a]) <= 3.0 * std::sqrt(s.var_p_W[a]);
      within[a] += in;
      all = all && in;
    }
    within[3] += all;
    ++r.estimator.samples;
    const int i = phase_of(r.phases, s.stamp_ns);
    if (i < 0) continue;
    r.phases[static_cast<std::size_t>(i)].estimate.add(s.stamp_ns, e);
    r.overall.estimate.add(s.stamp_ns, e);
  }
  // Dead reckoning: where it began and ended, how far off it got, and how the estimate came back.
  std::vector<std::pair<std::uint64_t, Eigen::Vector3d>> errors;  // per state with a truth sample
  for (const StateSample& s : rec.state) {
    const auto t = truth_at.find(s.stamp_ns);
    if (t != truth_at.end()) errors.emplace_back(s.stamp_ns, s.p_W - rec.truth[t->second].p_W);
  }
  for (std::size_t i = 0; i < rec.state.size(); ++i) {
    if (!rec.state[i].degraded || (i > 0 && rec.state[i - 1].degraded)) continue;
    std::size_t j = i;
    while (j + 1 < rec.state.size() && rec.state[j + 1].degraded) ++j;
    DegradedInterval d{rec.state[i].stamp_ns, rec.state[j].stamp_ns, 0.0, 0.0};
    for (std::size_t k = 0; k < errors.size(); ++k) {
      const std::uint64_t t = errors[k].first;
      if (t <= d.to_ns) d.error_at_end_m = errors[k].second.norm();
      if (k > 0 && t > d.to_ns && t <= d.to_ns + 1'000'000'000ULL) {
        d.jump_after_m = std::max(d.jump_after_m, (errors[k].second - errors[k - 1].second).norm());
      }
    }
    r.estimator.degraded.push_back(d);
    i = j;
  }
  if (r.estimator.samples > 0) {
    const double n = static_cast<double>(r.estimator.samples);
    r.estimator.within_3sigma = Eigen::Vector3d(within[0] / n, within[1] / n, within[2] / n);
    r.estimator.within_3sigma_all = static_cast<double>(within[3]) / n;
  }

  for (const PhaseReport& p : r.phases) {
    if (p.expected_samples >= 1.0 && static_cast<double>(p.truth_samples) < 0.99 * p.expected_samples) {
      r.warnings.push_back("phase '" + p.name + "': " + std::to_string(p.truth_samples) + " of " +
                           std::to_string(static_cast<std::uint64_t>(std::llround(p.expected_samples))) +
                           " ground truth samples recorded");
    }
  }

  std::string rejecting;
  for (const ComponentStatusSample& c : rec.final_status) {
    ComponentReport out{c.component, c.process, c.level, c.message, c.counters, {}};
    for (const auto& [name, value] : c.counters) {
      if (value > 0 && is_rejection_counter(name)) out.rejections.emplace_back(name, value);
    }
    if (!out.rejections.empty()) {
      rejecting += (rejecting.empty() ? "" : "; ") + c.component + ":";
      for (const auto& [name, value] : out.rejections) rejecting += " " + name + " " + std::to_string(value);
    }
    r.components.push_back(std::move(out));
  }
  if (!rejecting.empty()) r.warnings.push_back("components rejected or dropped input: " + rejecting);

  // A status writer shared by several components (one per process): the components' rows keep count
  // and rate, one more row for the writer carries the sequence analysis.
  std::map<std::string, std::vector<std::size_t>> by_writer;
  for (std::size_t i = 0; i < rec.streams.size(); ++i) {
    if (!rec.streams[i].sequence_writer.empty()) by_writer[rec.streams[i].sequence_writer].push_back(i);
  }
  for (const Stream& s : rec.streams) {
    TopicReport t = topic_report(s, nominal_hz);
    if (!s.sequence_writer.empty() && by_writer[s.sequence_writer].size() > 1) {
      t.numbered = false;
      t.first_seq = t.last_seq = t.missing_before_first = t.seq_gaps = t.lost_in_gaps = t.duplicates = 0;
    }
    r.topics.push_back(t);
  }
  for (const auto& [writer, members] : by_writer) {
    if (members.size() < 2) continue;
    Stream merged{rec.streams[members.front()].topic, "process " + writer, writer, {}};
    for (const std::size_t i : members) {
      const std::vector<MessageMeta>& m = rec.streams[i].messages;
      merged.messages.insert(merged.messages.end(), m.begin(), m.end());
    }
    TopicReport t = topic_report(merged, nominal_hz);
    t.nominal_hz *= static_cast<double>(members.size());
    t.rate_ratio = t.nominal_hz > 0.0 ? t.rate_hz / t.nominal_hz : 0.0;
    r.topics.push_back(t);
  }
  std::string late;
  for (const TopicReport& t : r.topics) {
    if (t.missing_before_first > 0) {
      late += (late.empty() ? "" : ", ") + t.topic + (t.writer.empty() ? "" : "[" + t.writer + "]") + " " +
              std::to_string(t.missing_before_first);
    }
  }
  if (!late.empty()) r.warnings.push_back("the recording began late; samples missing before the first: " + late);

  const std::vector<std::string>& hops = latency_hops();
  for (int h = 0; h + 1 < kChainTopics; ++h) {
    r.latency.push_back(latency_report(hops[static_cast<std::size_t>(h)], rec.chain[static_cast<std::size_t>(h)],
                                       rec.chain[static_cast<std::size_t>(h) + 1]));
  }
  r.latency.push_back(latency_report(hops.back(), rec.chain[kImu], rec.chain[kRotorCommand]));

  for (const TruthSample& t : rec.truth) {
    for (int i = 0; i < std::min(t.rotor_count, 8); ++i) {
      const double w = t.rotor_speed_rad_s[static_cast<std::size_t>(i)];
      if (static_cast<std::size_t>(i) >= r.rotors.size()) r.rotors.push_back({i + 1, w, w});
      RotorReport& rotor = r.rotors[static_cast<std::size_t>(i)];
      rotor.min_rad_s = std::min(rotor.min_rad_s, w);
      rotor.max_rad_s = std::max(rotor.max_rad_s, w);
    }
  }
  return r;
}
}  // namespace mavstack::report
