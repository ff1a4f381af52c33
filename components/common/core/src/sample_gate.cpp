#include "mavstack/common/sample_gate.hpp"

#include <algorithm>
#include <array>

namespace mavstack {

SampleGate::SampleGate(const SampleGateConfig& config) : config_(config) {
  config_.timeline_samples = std::max(config_.timeline_samples, 1);
  config_.max_jump_ns = std::max<std::uint64_t>(config_.max_jump_ns, 1);
}

SampleVerdict SampleGate::check(std::uint64_t stamp_ns, std::uint64_t seq, bool finite, bool repeat_expected) {
  if (!finite) return reject(SampleVerdict::kNonFinite);
  if (!has_last_) {
    run_ = 0;
    return accept(stamp_ns, seq, SampleVerdict::kAccepted);
  }
  if (seq == last_seq_ && stamp_ns == last_stamp_ns_) {
    if (!repeat_expected) return reject(SampleVerdict::kDuplicate);
    ++counters_.repeats;
    return SampleVerdict::kRepeat;
  }
  if (stamp_ns > last_stamp_ns_ && stamp_ns - last_stamp_ns_ <= config_.max_jump_ns) {
    if (seq == 0 || seq > last_seq_) return accept(stamp_ns, seq, SampleVerdict::kAccepted);
    if (seq == 1) {  // the writer started again (a respawned component): a new sequence on the same clock
      ++counters_.writer_restarts;
      return accept(stamp_ns, seq, SampleVerdict::kAccepted);
    }
    return reject(seq == last_seq_ ? SampleVerdict::kDuplicate : SampleVerdict::kReordered);
  }
  if (stamp_ns < last_stamp_ns_ && last_stamp_ns_ - stamp_ns > config_.max_jump_ns &&
      run_ < config_.timeline_samples) {
    // A young timeline far ahead of this sample is more likely the one from the future.
    ++counters_.timeline_changes;
    run_ = 0;
    return accept(stamp_ns, seq, SampleVerdict::kNewTimeline);
  }
  return reject_off_timeline(stamp_ns, seq,
                             stamp_ns > last_stamp_ns_ ? SampleVerdict::kFuture : SampleVerdict::kReordered,
                             repeat_expected);
}

SampleVerdict SampleGate::reject_off_timeline(std::uint64_t stamp_ns, std::uint64_t seq, SampleVerdict why,
                                              bool repeat_expected) {
  if (candidates_ > 0 && stamp_ns == candidate_stamp_ns_ && seq == candidate_seq_) {
    // The same candidate again: a re-send is no second vote (and, asked for, no second rejection).
    return repeat_expected ? why : reject(why);
  }
  const bool follows = candidates_ > 0 && stamp_ns > candidate_stamp_ns_ &&
                       stamp_ns - candidate_stamp_ns_ <= config_.max_jump_ns &&
                       (seq == 0 || seq == 1 || seq > candidate_seq_);
  candidates_ = follows ? candidates_ + 1 : 1;
  candidate_stamp_ns_ = stamp_ns;
  candidate_seq_ = seq;
  if (candidates_ < config_.timeline_samples) return reject(why);
  ++counters_.timeline_changes;
  run_ = config_.timeline_samples - 1;
  return accept(stamp_ns, seq, SampleVerdict::kNewTimeline);
}

SampleVerdict SampleGate::accept(std::uint64_t stamp_ns, std::uint64_t seq, SampleVerdict verdict) {
  has_last_ = true;
  last_stamp_ns_ = stamp_ns;
  last_seq_ = seq;
  run_ = std::min(run_ + 1, config_.timeline_samples);
  candidates_ = 0;
  ++counters_.accepted;
  return verdict;
}

SampleVerdict SampleGate::reject(SampleVerdict why) {
  switch (why) {
    case SampleVerdict::kDuplicate: ++counters_.duplicate; break;
    case SampleVerdict::kReordered: ++counters_.reordered; break;
    case SampleVerdict::kFuture: ++counters_.future; break;
    case SampleVerdict::kNonFinite: ++counters_.non_finite; break;
    case SampleVerdict::kBadSize: ++counters_.bad_size; break;
    default: break;
  }
  return why;
}

void SampleGate::reset() {
  has_last_ = false;
  last_stamp_ns_ = last_seq_ = 0;
  run_ = 0;
  candidates_ = 0;
  candidate_stamp_ns_ = candidate_seq_ = 0;
}

void append_gate_counters(std::string_view input, const SampleGateCounters& c,
                          std::vector<std::pair<std::string, std::uint64_t>>* out, bool sized) {
  const std::string prefix(input);
  out->emplace_back(prefix + "_duplicate", c.duplicate);
  out->emplace_back(prefix + "_reordered", c.reordered);
  out->emplace_back(prefix + "_future", c.future);
  out->emplace_back(prefix + "_non_finite", c.non_finite);
  if (sized) out->emplace_back(prefix + "_bad_size", c.bad_size);
  out->emplace_back(prefix + "_restarts", c.writer_restarts);
  out->emplace_back(prefix + "_timelines", c.timeline_changes);
}

bool is_rejection_counter(std::string_view name) {
  static constexpr std::array<std::string_view, 7> kSuffixes = {"_duplicate", "_reordered", "_future", "_non_finite",
                                                                "_bad_size",  "_dropped",   "_rejected"};
  for (const std::string_view suffix : kSuffixes) {
    if (name.size() > suffix.size() && name.substr(name.size() - suffix.size()) == suffix) return true;
  }
  return name == "bad_commands" || name == "rejected_trajectories" || name == "poses_invalid";
}

}  // namespace mavstack
