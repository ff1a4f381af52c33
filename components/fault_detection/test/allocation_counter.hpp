#pragma once
// Counts every operator new of the test process (replaced in allocation_counter.cpp, a TU of its
// own so that the compiler never sees malloc and operator new meet at a call site).

#include <cstdint>

namespace mavstack::fault_detection::test {

/// Whether operator new is counted (not in a sanitizer build, whose runtime owns operator new).
bool counting_allocations();
/// operator new calls since the start of the process (0 if not counting).
std::uint64_t allocation_count();

}  // namespace mavstack::fault_detection::test
