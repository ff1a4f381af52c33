#pragma once
// An endpoint's QoS as one line of text, as the QoS reports and describe_topic_qos() show it.
#include <fastdds/dds/core/policy/QosPolicies.hpp>

#include <string>

#include "mavstack/dds/topic_catalog.hpp"

namespace mavstack::dds::detail {
namespace fdds = eprosima::fastdds::dds;
namespace frtps = eprosima::fastrtps;

/// The topic's deadline (infinite if it has none).
frtps::Duration_t deadline_of(const TopicInfo& info);
/// "{reliability: ..., durability: ..., deadline: ...[, history: KEEP_LAST n]}" (no history for depth 0);
/// `monitored`: the deadline the runtime monitors (DeadlineMonitor) rather than a DDS QoS.
std::string summary(fdds::ReliabilityQosPolicyKind r, fdds::DurabilityQosPolicyKind d, const frtps::Duration_t& dl,
                    int depth, bool monitored = false);
}  // namespace mavstack::dds::detail
