#pragma once
// Fast DDS times as ns on the DDS implementation's clock (the host's realtime clock).
#include <fastdds/rtps/common/Time_t.h>

#include <cstdint>

namespace mavstack::dds::detail {
inline std::uint64_t to_ns(const eprosima::fastrtps::rtps::Time_t& t) { return static_cast<std::uint64_t>(t.to_ns()); }
}  // namespace mavstack::dds::detail
