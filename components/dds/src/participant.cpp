// The participant: one Fast DDS DomainParticipant per process from a profile of the mavstack XML file.
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "mavstack/common/log.hpp"
#include "mavstack/common/paths.hpp"
#include "participant_impl.hpp"

namespace mavstack::dds {
namespace {
constexpr const char* kLog = "dds";

bool file_exists(const std::string& path) { return std::ifstream(path).good(); }
}  // namespace

std::string default_qos_file() {
  if (const char* env = std::getenv("MAVSTACK_QOS_FILE"); env != nullptr && *env != '\0') return env;
  return paths::data_file("qos/mavstack_profiles.xml");
}

int default_domain_id() {
  if (const char* env = std::getenv("MAVSTACK_DOMAIN_ID"); env != nullptr && *env != '\0') {
    char* end = nullptr;
    const long id = std::strtol(env, &end, 10);
    if (*end != '\0' || id < 0 || id > 232) {
      throw std::runtime_error(std::string("MAVSTACK_DOMAIN_ID: expected an integer in 0..232, got '") + env + "'");
    }
    return static_cast<int>(id);
  }
  return 0;
}

fdds::Topic* Participant::Impl::topic_for(const std::string& dds_name, const msg::TypeEntry& type) {
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = topics.find(dds_name); it != topics.end()) return it->second;
  if (participant->find_type(type.name).empty()) {
    fdds::TypeSupport support(type.create_type_support());
    if (support.register_type(participant) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error(std::string("cannot register type '") + type.name + "'");
    }
  }
  fdds::Topic* topic = participant->create_topic(dds_name, type.name, fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error("cannot create topic '" + dds_name + "' of type " + type.name);
  topics[dds_name] = topic;
  return topic;
}

void Participant::Impl::on_participant_discovery(fdds::DomainParticipant*, frtps::rtps::ParticipantDiscoveryInfo&& info) {
  using S = frtps::rtps::ParticipantDiscoveryInfo;
  if (info.status == S::DISCOVERED_PARTICIPANT) {
    ++remote_participants;
  } else if (info.status == S::REMOVED_PARTICIPANT || info.status == S::DROPPED_PARTICIPANT) {
    --remote_participants;
    if (info.status == S::DROPPED_PARTICIPANT) {
      log::warn(kLog, "participant '" + std::string(info.info.m_participantName.c_str()) +
                          "' stopped answering (lease expired)");
    }
  }
}

namespace detail {
void load_profiles_once(const std::string& file) {
  static std::mutex m;
  static std::set<std::string> loaded;
  std::lock_guard<std::mutex> lock(m);
  if (loaded.count(file) != 0) return;
  if (!file_exists(file)) throw std::runtime_error("QoS profiles file '" + file + "' not found (set MAVSTACK_QOS_FILE)");
  if (fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("cannot load QoS profiles file '" + file + "'");
  }
  loaded.insert(file);
}
}  // namespace detail

Participant::Participant(const ParticipantOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& p = *impl_;
  p.name = options.name;
  p.qos_file = options.qos_file.empty() ? default_qos_file() : options.qos_file;
  p.domain_id = options.domain_id >= 0 ? options.domain_id : default_domain_id();
  detail::load_profiles_once(p.qos_file);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options.profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("participant profile '" + options.profile + "' not found in '" + p.qos_file + "'");
  }
  qos.name(options.name);
  // Without data_on_readers: a participant listener that takes it swallows every reader's on_data_available.
  // Without the deadline statuses (it does not handle them): Fast DDS 2.9.1 hands a deadline missed while an
  // endpoint is deleted (its own listener already unset) to the participant's listener through the wrong
  // type and crashes in DataWriterImpl::deadline_missed (seen in tests; eProsima/Fast-DDS#3423, fixed later).
  p.participant = factory->create_participant(static_cast<fdds::DomainId_t>(p.domain_id), qos, &p,
                                              fdds::StatusMask::all() >> fdds::StatusMask::data_on_readers() >>
                                                  fdds::StatusMask::offered_deadline_missed() >>
                                                  fdds::StatusMask::requested_deadline_missed());
  if (p.participant == nullptr) {
    throw std::runtime_error("cannot create participant '" + options.name + "' on domain " +
                             std::to_string(p.domain_id) + " with profile '" + options.profile + "'");
  }
  p.publisher = p.participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  p.subscriber = p.participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (p.publisher == nullptr || p.subscriber == nullptr) {
    factory->delete_participant(p.participant);
    throw std::runtime_error("cannot create publisher/subscriber of participant '" + options.name + "'");
  }
}

Participant::~Participant() {
  Impl& p = *impl_;
  p.participant->set_listener(nullptr);
  p.participant->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(p.participant);
}

int Participant::domain_id() const { return impl_->domain_id; }
const std::string& Participant::name() const { return impl_->name; }
const std::string& Participant::qos_file() const { return impl_->qos_file; }
int Participant::discovered_participants() const { return impl_->remote_participants.load(); }
}  // namespace mavstack::dds
