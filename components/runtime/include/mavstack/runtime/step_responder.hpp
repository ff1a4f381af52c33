#pragma once
// The component side of the lockstep protocol (lockstep.hpp): one answer per step, repeated on request.
#include <cstdint>
#include <optional>

#include "mavstack/dds/endpoint.hpp"

namespace mavstack::runtime {
/// Answers each step (an input stamp) once and writes the same answer again (same sample, same sequence
/// number) when the step is asked for again. Not thread-safe: call it where the component computes.
template <class Out>
class StepResponder {
 public:
  explicit StepResponder(dds::Writer<Out>& writer) : writer_(writer) {}
  bool answered(std::uint64_t stamp_ns) const { return stamp_ && stamp_ns <= *stamp_; }
  /// If step `stamp_ns` was the one answered last, writes that answer again and returns true.
  bool repeat(std::uint64_t stamp_ns) {
    if (!stamp_ || *stamp_ != stamp_ns) return false;
    writer_.write(last_);
    ++repeats_;
    return true;
  }
  /// Publishes `out` (numbered) as the answer to step `stamp_ns`.
  void answer(std::uint64_t stamp_ns, Out& out) {
    writer_.publish(out);
    last_ = out;
    stamp_ = stamp_ns;
  }
  /// Forgets the steps answered (the component started over on a new timeline of stamps).
  void reset() { stamp_.reset(); }
  const Out& last() const { return last_; }
  std::uint64_t repeats() const { return repeats_; }

 private:
  dds::Writer<Out>& writer_;
  Out last_{};
  std::optional<std::uint64_t> stamp_;  // none yet: stamp 0 is a valid first step
  std::uint64_t repeats_{0};
};
}  // namespace mavstack::runtime
