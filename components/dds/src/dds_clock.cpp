#include "dds_clock.hpp"

#include "mavstack/dds/endpoint.hpp"

namespace mavstack::dds {
std::uint64_t dds_clock_now_ns() {
  eprosima::fastrtps::rtps::Time_t t;
  eprosima::fastrtps::rtps::Time_t::now(t);
  return detail::to_ns(t);
}
}  // namespace mavstack::dds
