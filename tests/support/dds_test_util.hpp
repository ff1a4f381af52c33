#pragma once
// For DDS tests: a participant on a test's own domain, and polling for what discovery brings in time.
#include <chrono>
#include <string>
#include <thread>

#include "mavstack/dds/participant.hpp"

namespace mavstack::test {
inline dds::Participant make_participant(int domain, const std::string& name) {
  dds::ParticipantOptions o;
  o.domain_id = domain;
  o.name = name;
  return dds::Participant(o);
}

/// True as soon as p() holds, false if it still does not after timeout_s.
template <class Predicate>
bool wait_until(Predicate p, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (p()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return p();
}
}  // namespace mavstack::test
