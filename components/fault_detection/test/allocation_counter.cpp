#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

// Sanitizers replace operator new themselves (and match it with their delete): no counting there.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define MAVSTACK_COUNT_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define MAVSTACK_COUNT_ALLOCATIONS 0
#endif
#endif
#ifndef MAVSTACK_COUNT_ALLOCATIONS
#define MAVSTACK_COUNT_ALLOCATIONS 1
#endif

namespace {
std::atomic<std::uint64_t> g_allocations{0};
}  // namespace

#if MAVSTACK_COUNT_ALLOCATIONS
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace mavstack::fault_detection::test {
bool counting_allocations() { return MAVSTACK_COUNT_ALLOCATIONS != 0; }
std::uint64_t allocation_count() { return g_allocations.load(); }
}  // namespace mavstack::fault_detection::test
