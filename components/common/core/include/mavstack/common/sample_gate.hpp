#pragma once
// The checks every component applies to each sample of a live input stream before acting on it: stamps
// against the component's own expectation, sequence numbers, finiteness. Pure: no DDS, no clock, no
// allocation; a few comparisons per sample (the 1 kHz paths call it).
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mavstack {

struct SampleGateConfig {
  // A stamp further ahead of the last accepted one is from the far future (ns), > 0. One second: far
  // beyond a step (1 ms) or the estimator's IMU gap (20 ms), far below a clock that is simply wrong.
  std::uint64_t max_jump_ns{1'000'000'000};
  // Consecutive samples that must agree on another timeline (simulator restarted, a long stall) before
  // it is adopted, >= 1. They agree when each is after the previous one by at most max_jump_ns.
  int timeline_samples{3};
};

enum class SampleVerdict : std::uint8_t {
  kAccepted,
  kNewTimeline,  // accepted, on a timeline adopted with it: the component starts over as after a reset
  kRepeat,       // the last accepted sample again where the protocol re-sends it (lockstep): no rejection
  kDuplicate,    // the last accepted sequence number again (another stamp, or a re-send nobody asked for)
  kReordered,    // an older sequence number, or a stamp not after the last accepted one
  kFuture,       // stamped more than max_jump_ns after the last accepted sample
  kNonFinite,    // NaN or infinite values
  kBadSize,      // a size that does not fit (e.g. the vehicle's rotor count): the caller's check, reject()
};

/// True for the verdicts whose sample the component acts on.
inline bool accepted(SampleVerdict v) { return v == SampleVerdict::kAccepted || v == SampleVerdict::kNewTimeline; }

/// Counters since construction (reset() keeps them).
struct SampleGateCounters {
  std::uint64_t accepted{0};
  std::uint64_t repeats{0};     // protocol re-sends of the last accepted sample
  std::uint64_t duplicate{0};
  std::uint64_t reordered{0};
  std::uint64_t future{0};
  std::uint64_t non_finite{0};
  std::uint64_t bad_size{0};
  std::uint64_t writer_restarts{0};   // sequence numbers starting again at 1 on a consistent stamp
  std::uint64_t timeline_changes{0};  // timelines adopted after timeline_samples agreeing samples
  std::uint64_t rejected() const { return duplicate + reordered + future + non_finite + bad_size; }
};

/// Classifies the samples of one input stream (one writer in the nominal case). Rules, in order:
///  - not finite: rejected;
///  - the first sample (or the first after reset()) starts a provisional timeline;
///  - the last accepted (seq, stamp) again: kRepeat if `repeat_expected`, else a duplicate;
///  - a stamp after the last accepted one by at most max_jump_ns is accepted if its seq is newer, or 1 (the
///    writer restarted: counted), or 0 (a writer that does not number); the same seq is a duplicate, an
///    older one reordered;
///  - any other stamp is rejected (kFuture ahead, kReordered behind) and becomes a candidate for a new
///    timeline: timeline_samples consecutive candidates, each after the previous one by at most
///    max_jump_ns, adopt it (kNewTimeline on the last). An accepted sample in between clears them.
///  - while the timeline holds fewer than timeline_samples samples, a sample more than max_jump_ns
///    before it replaces it at once (kNewTimeline): a lone far-future first sample cannot blind the
///    stream; a lone far-past one is outvoted by the candidates after it.
/// Not thread-safe: one caller per stream.
class SampleGate {
 public:
  explicit SampleGate(const SampleGateConfig& config = {});

  /// `seq`: header.seq (0: the writer does not number). `repeat_expected`: the protocol may send the last
  /// sample again (lockstep re-sends); the caller then answers it again.
  SampleVerdict check(std::uint64_t stamp_ns, std::uint64_t seq, bool finite, bool repeat_expected = false);
  /// Counts a rejection the caller found itself (e.g. a size that does not fit the vehicle) and returns it.
  SampleVerdict reject(SampleVerdict why);
  /// Forgets the timeline: the next sample starts a new one (the component was reset). Counters stay.
  void reset();

  const SampleGateCounters& counters() const { return counters_; }
  bool has_timeline() const { return has_last_; }
  std::uint64_t last_stamp_ns() const { return last_stamp_ns_; }  // of the last accepted sample

 private:
  SampleVerdict reject_off_timeline(std::uint64_t stamp_ns, std::uint64_t seq, SampleVerdict why,
                                    bool repeat_expected);
  SampleVerdict accept(std::uint64_t stamp_ns, std::uint64_t seq, SampleVerdict verdict);

  SampleGateConfig config_;
  SampleGateCounters counters_;
  bool has_last_{false};
  std::uint64_t last_stamp_ns_{0}, last_seq_{0};
  int run_{0};  // samples accepted on this timeline, saturating at timeline_samples
  int candidates_{0};
  std::uint64_t candidate_stamp_ns_{0}, candidate_seq_{0};
};

/// Appends `<input>_duplicate`, `_reordered`, `_future`, `_non_finite` (the rejections; `_bad_size` too if
/// `sized`), `_restarts` and `_timelines` to a component's health counters. A status counter name has at
/// most 32 characters: inputs up to 21.
void append_gate_counters(std::string_view input, const SampleGateCounters& counters,
                          std::vector<std::pair<std::string, std::uint64_t>>* out, bool sized = false);

namespace detail {
inline bool finite_values(double v) { return std::isfinite(v); }
template <class Array>
bool finite_values(const Array& values) {
  for (const double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}
}  // namespace detail

/// True if every number is finite: doubles and arrays of doubles (a message's fields).
template <class... Values>
bool all_finite(const Values&... values) {
  return (detail::finite_values(values) && ...);
}

/// True for a health counter name that counts rejected or dropped input (`mav report` highlights them).
bool is_rejection_counter(std::string_view name);

}  // namespace mavstack
