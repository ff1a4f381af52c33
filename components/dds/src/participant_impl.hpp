#pragma once
// Participant::Impl: the Fast DDS participant with its publisher and subscriber, its topics, its local
// routes, the remote endpoints it discovered and its own endpoints. Defined across the sources of this
// folder, one concern each: participant.cpp, qos_report.cpp, local_route.cpp.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "mavstack/dds/deadline_monitor.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/dds/participant.hpp"
#include "mavstack/msg/type_table.hpp"

namespace mavstack::dds {
namespace fdds = eprosima::fastdds::dds;
namespace frtps = eprosima::fastrtps;

struct RemoteEndpoint {
  std::string guid;
  bool is_writer;
  std::string qos;
};

struct LocalRoute;

struct Participant::Impl : public fdds::DomainParticipantListener {
  fdds::DomainParticipant* participant{nullptr};
  fdds::Publisher* publisher{nullptr};
  fdds::Subscriber* subscriber{nullptr};
  std::string name;
  std::string qos_file;
  int domain_id{0};
  std::atomic<int> remote_participants{0};

  mutable std::mutex mutex;
  std::map<std::string, fdds::Topic*> topics;                     // by DDS name
  std::map<std::string, std::vector<RemoteEndpoint>> remote;      // by DDS topic name
  std::vector<QosProblem> problems;
  std::map<std::string, std::shared_ptr<LocalRoute>> routes;      // by DDS topic name + QoS profile
  DeadlineMonitor deadlines;                                      // the endpoints' deadlines
  std::set<detail::ReaderCore::Impl*> readers;                    // guarded by mutex
  std::set<detail::WriterCore::Impl*> writers;                    // guarded by mutex

  std::shared_ptr<LocalRoute> route_for(const std::string& dds_name, const std::string& profile);  // local_route.cpp
  fdds::Topic* topic_for(const std::string& dds_name, const msg::TypeEntry& type);

  void on_participant_discovery(fdds::DomainParticipant*, frtps::rtps::ParticipantDiscoveryInfo&& info) override;
  // The remote endpoints' QoS, for the reports of report_incompatible (qos_report.cpp).
  void on_subscriber_discovery(fdds::DomainParticipant*, frtps::rtps::ReaderDiscoveryInfo&& info) override;
  void on_publisher_discovery(fdds::DomainParticipant*, frtps::rtps::WriterDiscoveryInfo&& info) override;
  void remember(const std::string& topic, const std::string& guid, bool is_writer, const std::string& qos, bool gone);
  // Loud, with both sides: silent non-matching on QoS is the classic DDS integration trap.
  void report_incompatible(const std::string& topic, bool local_is_writer, const std::string& local_qos,
                           fdds::QosPolicyId_t policy);
};

namespace detail {
/// Loads a QoS profiles file into Fast DDS once per process. @throws std::runtime_error naming the file.
void load_profiles_once(const std::string& file);
}  // namespace detail
}  // namespace mavstack::dds
