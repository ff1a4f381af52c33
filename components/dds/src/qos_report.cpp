// QoS as text and the reports of incompatible QoS, with the remote side's settings as discovered.
#include "qos_report.hpp"

#include <fastdds/rtps/builtin/data/ReaderProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastrtps/attributes/PublisherAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <sstream>
#include <stdexcept>

#include "mavstack/common/log.hpp"
#include "participant_impl.hpp"

namespace mavstack::dds {
namespace detail {
namespace {
std::string reliability_name(fdds::ReliabilityQosPolicyKind k) {
  return k == fdds::RELIABLE_RELIABILITY_QOS ? "RELIABLE" : "BEST_EFFORT";
}
std::string durability_name(fdds::DurabilityQosPolicyKind k) {
  switch (k) {
    case fdds::VOLATILE_DURABILITY_QOS: return "VOLATILE";
    case fdds::TRANSIENT_LOCAL_DURABILITY_QOS: return "TRANSIENT_LOCAL";
    case fdds::TRANSIENT_DURABILITY_QOS: return "TRANSIENT";
    case fdds::PERSISTENT_DURABILITY_QOS: return "PERSISTENT";
  }
  return "?";
}
std::string duration_text(const frtps::Duration_t& d) {
  if (d == frtps::c_TimeInfinite) return "infinite";
  std::ostringstream s;
  s << d.to_ns() / 1e6 << " ms";
  return s.str();
}
}  // namespace

frtps::Duration_t deadline_of(const TopicInfo& info) {
  const double s = info.deadline_s();
  return s > 0.0 ? frtps::Duration_t(s) : frtps::c_TimeInfinite;
}
std::string summary(fdds::ReliabilityQosPolicyKind r, fdds::DurabilityQosPolicyKind d, const frtps::Duration_t& dl,
                    int depth, bool monitored) {
  std::string s = "{reliability: " + reliability_name(r) + ", durability: " + durability_name(d) +
                  ", deadline: " + duration_text(dl) + (monitored && dl != frtps::c_TimeInfinite ? " (runtime)" : "");
  if (depth > 0) s += ", history: KEEP_LAST " + std::to_string(depth);
  return s + "}";
}
}  // namespace detail

namespace {
constexpr const char* kLog = "dds";

std::string policy_name(fdds::QosPolicyId_t id) {
  switch (id) {
    case fdds::RELIABILITY_QOS_POLICY_ID: return "RELIABILITY";
    case fdds::DURABILITY_QOS_POLICY_ID: return "DURABILITY";
    case fdds::DEADLINE_QOS_POLICY_ID: return "DEADLINE";
    case fdds::LIVELINESS_QOS_POLICY_ID: return "LIVELINESS";
    case fdds::OWNERSHIP_QOS_POLICY_ID: return "OWNERSHIP";
    case fdds::LATENCYBUDGET_QOS_POLICY_ID: return "LATENCY_BUDGET";
    case fdds::DESTINATIONORDER_QOS_POLICY_ID: return "DESTINATION_ORDER";
    case fdds::PRESENTATION_QOS_POLICY_ID: return "PRESENTATION";
    case fdds::DATAREPRESENTATION_QOS_POLICY_ID: return "DATA_REPRESENTATION";
    default: return "policy " + std::to_string(static_cast<int>(id));
  }
}
std::string guid_text(const frtps::rtps::GUID_t& g) {
  std::ostringstream s;
  s << g;
  return s.str();
}
}  // namespace

std::string describe_topic_qos(const TopicInfo& topic, const std::string& qos_file) {
  const std::string file = qos_file.empty() ? default_qos_file() : qos_file;
  detail::load_profiles_once(file);
  frtps::PublisherAttributes attributes;
  if (frtps::xmlparser::XMLProfileManager::fillPublisherAttributes(topic.qos_profile, attributes, false) !=
      frtps::xmlparser::XMLP_ret::XML_OK) {
    throw std::runtime_error("data_writer profile '" + topic.qos_profile + "' not found in '" + file + "'");
  }
  return detail::summary(attributes.qos.m_reliability.kind, attributes.qos.m_durability.kind, detail::deadline_of(topic),
                         attributes.topic.historyQos.depth, true);
}

void Participant::Impl::on_subscriber_discovery(fdds::DomainParticipant*, frtps::rtps::ReaderDiscoveryInfo&& info) {
  const auto& d = info.info;
  const bool gone = info.status == frtps::rtps::ReaderDiscoveryInfo::REMOVED_READER;
  remember(d.topicName().to_string(), guid_text(d.guid()), false,
           detail::summary(d.m_qos.m_reliability.kind, d.m_qos.m_durability.kind, d.m_qos.m_deadline.period, 0), gone);
}

void Participant::Impl::on_publisher_discovery(fdds::DomainParticipant*, frtps::rtps::WriterDiscoveryInfo&& info) {
  const auto& d = info.info;
  const bool gone = info.status == frtps::rtps::WriterDiscoveryInfo::REMOVED_WRITER;
  remember(d.topicName().to_string(), guid_text(d.guid()), true,
           detail::summary(d.m_qos.m_reliability.kind, d.m_qos.m_durability.kind, d.m_qos.m_deadline.period, 0), gone);
}

void Participant::Impl::remember(const std::string& topic, const std::string& guid, bool is_writer,
                                 const std::string& qos, bool gone) {
  std::lock_guard<std::mutex> lock(mutex);
  auto& list = remote[topic];
  for (auto it = list.begin(); it != list.end(); ++it) {
    if (it->guid == guid) {
      list.erase(it);
      break;
    }
  }
  if (!gone) list.push_back({guid, is_writer, qos});
}

void Participant::Impl::report_incompatible(const std::string& topic, bool local_is_writer, const std::string& local_qos,
                                            fdds::QosPolicyId_t policy) {
  QosProblem p;
  p.topic = topic;
  p.policy = policy_name(policy);
  p.local = local_qos;
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const RemoteEndpoint& r : remote[topic]) {
      if (r.is_writer == local_is_writer) continue;
      p.remote += (p.remote.empty() ? "" : "; ") + std::string(r.is_writer ? "writer " : "reader ") + r.guid + " " + r.qos;
    }
  }
  if (p.remote.empty()) p.remote = "unknown (not yet discovered)";
  p.text = "incompatible QoS on topic '" + topic + "' (policy " + p.policy + "): local " +
           (local_is_writer ? "writer offers " : "reader requests ") + p.local + ", remote " +
           (local_is_writer ? "reader(s) request " : "writer(s) offer ") + p.remote +
           "; they will not communicate. Check deploy/qos profiles and idl/topics.yaml.";
  log::error(kLog, "participant '" + name + "': " + p.text);
  std::lock_guard<std::mutex> lock(mutex);
  problems.push_back(std::move(p));
}

std::vector<QosProblem> Participant::qos_problems() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->problems;
}
}  // namespace mavstack::dds
