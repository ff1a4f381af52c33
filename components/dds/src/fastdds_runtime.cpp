// All Fast DDS code of the runtime lives in this one translation unit (its headers are slow to compile).
#include <fastdds/dds/core/policy/QosPolicies.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/builtin/data/ReaderProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/rtps/common/WriteParams.h>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>
#include <fastrtps/attributes/PublisherAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "mavstack/common/latency_stats.hpp"
#include "mavstack/common/log.hpp"
#include "mavstack/common/paths.hpp"
#include "mavstack/dds/deadline_monitor.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/dds/participant.hpp"

namespace fdds = eprosima::fastdds::dds;
namespace frtps = eprosima::fastrtps;

namespace mavstack::dds {
namespace {
constexpr const char* kLog = "dds";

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
frtps::Duration_t deadline_of(const TopicInfo& info) {
  const double s = info.deadline_s();
  return s > 0.0 ? frtps::Duration_t(s) : frtps::c_TimeInfinite;
}
// `monitored`: the deadline the runtime monitors (DeadlineMonitor) rather than a DDS QoS.
std::string summary(fdds::ReliabilityQosPolicyKind r, fdds::DurabilityQosPolicyKind d, const frtps::Duration_t& dl,
                    int depth, bool monitored = false) {
  std::string s = "{reliability: " + reliability_name(r) + ", durability: " + durability_name(d) +
                  ", deadline: " + duration_text(dl) + (monitored && dl != frtps::c_TimeInfinite ? " (runtime)" : "");
  if (depth > 0) s += ", history: KEEP_LAST " + std::to_string(depth);
  return s + "}";
}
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
std::uint64_t to_ns(const frtps::rtps::Time_t& t) { return static_cast<std::uint64_t>(t.to_ns()); }
bool file_exists(const std::string& path) { return std::ifstream(path).good(); }
}  // namespace

std::uint64_t dds_clock_now_ns() {
  frtps::rtps::Time_t t;
  frtps::rtps::Time_t::now(t);
  return to_ns(t);
}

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

struct RemoteEndpoint {
  std::string guid;
  bool is_writer;
  std::string qos;
};

// In-process delivery between the endpoints of one participant (one process, so the components composed in
// it): a writer calls its local readers' callbacks directly, in its own thread, so a chain of composed
// components runs as nested calls without serialization, and the DDS writes (recorder, other processes)
// come after the whole chain has answered (DeferredWrite). Each DDS sample carries the time the component
// published it as source timestamp. Readers drop the DDS copies of samples they already got.
// Only volatile topics, and only between endpoints with the same QoS profile (they would match in DDS too):
// a late-joining reader of a transient-local topic needs the DDS history.
struct LocalSink {
  std::mutex mutex;  // serializes callbacks of one reader (DDS listener and local writers)
  bool alive{true};  // false once the reader is being destroyed
  std::function<void(const void*, const SampleInfo&)> deliver;
};

// Writes made inside a local delivery wait for the outermost write of the thread, so that no DDS write
// (serialization, the recorder's UDP datagram, other processes' shared memory) delays the rest of the chain.
struct DeferredWrite {
  detail::WriterCore::Impl* writer;
  void* sample;  // a copy, freed after the write
  frtps::rtps::Time_t source_timestamp;
};
struct ThreadDelivery {
  int depth{0};  // nested local deliveries on this thread
  std::vector<DeferredWrite> deferred;
};
thread_local ThreadDelivery t_delivery;

bool in_local_delivery() { return t_delivery.depth > 0; }

struct LocalRoute {
  struct Members {
    std::vector<std::shared_ptr<LocalSink>> sinks;
    std::vector<frtps::rtps::GUID_t> writers;
  };
  std::mutex mutex;  // guards the pointer; readers of the list take a snapshot
  std::shared_ptr<const Members> members{std::make_shared<const Members>()};

  std::shared_ptr<const Members> snapshot() {
    std::lock_guard<std::mutex> lock(mutex);
    return members;
  }
  template <class Edit>
  void edit(Edit e) {
    std::lock_guard<std::mutex> lock(mutex);
    auto next = std::make_shared<Members>(*members);
    e(*next);
    members = std::move(next);
  }
  bool has_writer(const frtps::rtps::GUID_t& guid) {
    const auto m = snapshot();
    return std::find(m->writers.begin(), m->writers.end(), guid) != m->writers.end();
  }
};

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

  std::shared_ptr<LocalRoute> route_for(const std::string& dds_name, const std::string& profile) {
    std::lock_guard<std::mutex> lock(mutex);
    auto& r = routes[dds_name + '\n' + profile];
    if (!r) r = std::make_shared<LocalRoute>();
    return r;
  }

  fdds::Topic* topic_for(const std::string& dds_name, const msg::TypeEntry& type) {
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

  void on_participant_discovery(fdds::DomainParticipant*, frtps::rtps::ParticipantDiscoveryInfo&& info) override {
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

  void on_subscriber_discovery(fdds::DomainParticipant*, frtps::rtps::ReaderDiscoveryInfo&& info) override {
    const auto& d = info.info;
    const bool gone = info.status == frtps::rtps::ReaderDiscoveryInfo::REMOVED_READER;
    remember(d.topicName().to_string(), guid_text(d.guid()), false,
             summary(d.m_qos.m_reliability.kind, d.m_qos.m_durability.kind, d.m_qos.m_deadline.period, 0), gone);
  }

  void on_publisher_discovery(fdds::DomainParticipant*, frtps::rtps::WriterDiscoveryInfo&& info) override {
    const auto& d = info.info;
    const bool gone = info.status == frtps::rtps::WriterDiscoveryInfo::REMOVED_WRITER;
    remember(d.topicName().to_string(), guid_text(d.guid()), true,
             summary(d.m_qos.m_reliability.kind, d.m_qos.m_durability.kind, d.m_qos.m_deadline.period, 0), gone);
  }

  void remember(const std::string& topic, const std::string& guid, bool is_writer, const std::string& qos, bool gone) {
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

  // Loud, with both sides: silent non-matching on QoS is the classic DDS integration trap.
  void report_incompatible(const std::string& topic, bool local_is_writer, const std::string& local_qos,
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
};

namespace {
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
}  // namespace

std::string describe_topic_qos(const TopicInfo& topic, const std::string& qos_file) {
  const std::string file = qos_file.empty() ? default_qos_file() : qos_file;
  load_profiles_once(file);
  frtps::PublisherAttributes attributes;
  if (frtps::xmlparser::XMLProfileManager::fillPublisherAttributes(topic.qos_profile, attributes, false) !=
      frtps::xmlparser::XMLP_ret::XML_OK) {
    throw std::runtime_error("data_writer profile '" + topic.qos_profile + "' not found in '" + file + "'");
  }
  return summary(attributes.qos.m_reliability.kind, attributes.qos.m_durability.kind, deadline_of(topic),
                 attributes.topic.historyQos.depth, true);
}

Participant::Participant(const ParticipantOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& p = *impl_;
  p.name = options.name;
  p.qos_file = options.qos_file.empty() ? default_qos_file() : options.qos_file;
  p.domain_id = options.domain_id >= 0 ? options.domain_id : default_domain_id();
  load_profiles_once(p.qos_file);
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
std::vector<QosProblem> Participant::qos_problems() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->problems;
}

namespace detail {
namespace {
// Shared by writer and reader: matched count with a condition variable to wait on.
struct MatchState {
  mutable std::mutex mutex;
  mutable std::condition_variable cv;
  int matched{0};
  std::atomic<std::uint64_t> samples{0}, lost{0}, incompatible{0};
  DeadlineRegistration deadline;  // empty: the topic has none

  void set(int count) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      matched = count;
    }
    cv.notify_all();
  }
  int get() const {
    std::lock_guard<std::mutex> lock(mutex);
    return matched;
  }
  bool wait(int count, double timeout_s) const {
    std::unique_lock<std::mutex> lock(mutex);
    return cv.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return matched >= count; });
  }
  EndpointCounters counters() const {
    return EndpointCounters{samples.load(), deadline.misses(), lost.load(), incompatible.load()};
  }
};

const TopicInfo& checked_topic(std::string_view key, const msg::TypeEntry& type) {
  const TopicInfo& info = TopicCatalog::builtin().get(key);
  if (info.type != type.name) {
    throw std::runtime_error("topic '" + info.key + "' carries " + info.type + ", not " + type.name);
  }
  return info;
}

// The topic's deadline is monitored by the participant's DeadlineMonitor, not set as DDS QoS: Fast DDS
// restarts its deadline timer on the event thread for every sample (deadline_monitor.hpp).
void watch_deadline(Participant::Impl& p, const TopicInfo& info, MatchState& state) {
  if (info.deadline_s() > 0.0) state.deadline.watch(p.deadlines, std::llround(info.deadline_s() * 1e9));
}
}  // namespace

struct WriterCore::Impl : public fdds::DataWriterListener {
  Participant::Impl* participant;
  const TopicInfo* info;
  std::string dds_name;
  std::string profile;
  std::string local_qos;
  fdds::DataWriter* writer{nullptr};
  std::shared_ptr<LocalRoute> route;  // null: DDS only
  const msg::TypeEntry* type{nullptr};
  MatchState state;
  std::atomic<int> foreign{0};  // matched readers of another DDS implementation

  bool dds_write(const void* sample, const frtps::rtps::Time_t& source_timestamp) {
    frtps::rtps::WriteParams params;
    params.source_timestamp(source_timestamp);
    const bool ok = writer->write(const_cast<void*>(sample), params);
    if (ok) ++state.samples;
    return ok;
  }

  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    // Called once per match or unmatch, naming that reader: its GUID prefix starts with its vendor id.
    const frtps::rtps::GUID_t reader = frtps::rtps::iHandle2GUID(s.last_subscription_handle);
    if (reader.guidPrefix.value[0] != frtps::rtps::c_VendorId_eProsima[0] ||
        reader.guidPrefix.value[1] != frtps::rtps::c_VendorId_eProsima[1]) {
      foreign += s.current_count_change;
    }
    state.set(s.current_count);
  }
  void on_offered_incompatible_qos(fdds::DataWriter*, const fdds::OfferedIncompatibleQosStatus& s) override {
    ++state.incompatible;
    participant->report_incompatible(dds_name, true, local_qos, s.last_policy_id);
  }
};

WriterCore::WriterCore(Participant& participant, std::string_view topic_key, const msg::TypeEntry& type,
                       const EndpointOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.participant = &participant.impl();
  w.type = &type;
  w.info = &checked_topic(topic_key, type);
  w.dds_name = w.info->dds_name + options.topic_suffix;
  w.profile = options.qos_profile.empty() ? w.info->qos_profile : options.qos_profile;
  fdds::DataWriterQos qos;
  if (w.participant->publisher->get_datawriter_qos_from_profile(w.profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("topic '" + w.dds_name + "': data_writer profile '" + w.profile + "' not found in '" +
                             w.participant->qos_file + "'");
  }
  w.local_qos = summary(qos.reliability().kind, qos.durability().kind, deadline_of(*w.info), qos.history().depth, true);
  fdds::Topic* topic = w.participant->topic_for(w.dds_name, type);
  w.writer = w.participant->publisher->create_datawriter(topic, qos, &w, fdds::StatusMask::all());
  if (w.writer == nullptr) {
    throw std::runtime_error("cannot create DataWriter on topic '" + w.dds_name + "' with profile '" + w.profile + "'");
  }
  watch_deadline(*w.participant, *w.info, w.state);
  if (qos.durability().kind == fdds::VOLATILE_DURABILITY_QOS) {
    w.route = w.participant->route_for(w.dds_name, w.profile);
    const frtps::rtps::GUID_t guid = w.writer->guid();
    w.route->edit([&](LocalRoute::Members& m) { m.writers.push_back(guid); });
  }
  std::lock_guard<std::mutex> lock(w.participant->mutex);
  w.participant->writers.insert(&w);
}

WriterCore::~WriterCore() {
  {
    std::lock_guard<std::mutex> lock(impl_->participant->mutex);
    impl_->participant->writers.erase(impl_.get());
  }
  if (impl_->route) {
    const frtps::rtps::GUID_t guid = impl_->writer->guid();
    impl_->route->edit([&](LocalRoute::Members& m) {
      m.writers.erase(std::remove(m.writers.begin(), m.writers.end(), guid), m.writers.end());
    });
  }
  impl_->writer->set_listener(nullptr);
  impl_->participant->publisher->delete_datawriter(impl_->writer);
}

bool WriterCore::write(const void* sample) {
  Impl& w = *impl_;
  frtps::rtps::Time_t stamp;
  frtps::rtps::Time_t::now(stamp);  // the DDS clock, as for samples of other processes
  w.state.deadline.note_sample();
  ThreadDelivery& td = t_delivery;
  // Queued before the local delivery, so that the deferred writes go out in publish order.
  if (td.depth > 0) td.deferred.push_back({&w, w.type->copy_sample(sample), stamp});
  if (w.route) {
    const std::uint64_t t = to_ns(stamp);
    const auto members = w.route->snapshot();
    struct Depth {
      int& d;
      explicit Depth(int& x) : d(++x) {}
      ~Depth() { --d; }
    } depth(td.depth);
    for (const auto& sink : members->sinks) {
      std::lock_guard<std::mutex> lock(sink->mutex);
      if (sink->alive) sink->deliver(sample, SampleInfo{t, t});
    }
  }
  if (td.depth > 0) return true;
  const bool ok = w.dds_write(sample, stamp);
  std::vector<DeferredWrite> deferred;
  deferred.swap(td.deferred);  // a DDS listener called by these writes may publish and flush its own
  for (DeferredWrite& d : deferred) {
    d.writer->dds_write(d.sample, d.source_timestamp);
    d.writer->type->destroy_sample(d.sample);
  }
  return ok;
}
int WriterCore::matched() const { return impl_->state.get(); }
bool WriterCore::wait_for_matched(int count, double timeout_s) const { return impl_->state.wait(count, timeout_s); }
const TopicInfo& WriterCore::topic() const { return *impl_->info; }
const std::string& WriterCore::dds_name() const { return impl_->dds_name; }
EndpointCounters WriterCore::counters() const { return impl_->state.counters(); }

struct ReaderCore::Impl : public fdds::DataReaderListener {
  Participant::Impl* participant;
  const TopicInfo* info;
  std::string dds_name;
  std::string profile;
  std::string local_qos;
  fdds::DataReader* reader{nullptr};
  fdds::TypeSupport type_support;
  void* buffer{nullptr};  // one sample, reused by the listener thread
  Callback callback;
  std::shared_ptr<LocalSink> sink{std::make_shared<LocalSink>()};  // its mutex guards buffer and callback
  std::shared_ptr<LocalRoute> route;                                 // null: DDS only
  frtps::rtps::GuidPrefix_t own_prefix;                              // this participant's
  MatchState state;
  mutable std::mutex latency_mutex;      // a leaf lock: taken under sink->mutex or the participant's
  LatencyHistogram latency{5'000'000};  // DDS deliveries only

  void accept(const void* sample, const SampleInfo& sample_info) {  // sink->mutex held
    ++state.samples;
    state.deadline.note_sample();
    callback(sample, sample_info);
  }

  void on_data_available(fdds::DataReader* r) override {
    std::lock_guard<std::mutex> lock(sink->mutex);
    fdds::SampleInfo si;
    while (r->take_next_sample(buffer, &si) == ReturnCode_t::RETCODE_OK) {
      if (!si.valid_data) continue;
      const frtps::rtps::GUID_t& writer = si.sample_identity.writer_guid();
      // Delivered in-process already; only this participant's writers can be on its route.
      if (route && writer.guidPrefix == own_prefix && route->has_writer(writer)) continue;
      const SampleInfo stamps{to_ns(si.source_timestamp), to_ns(si.reception_timestamp)};
      if (stamps.reception_timestamp_ns >= stamps.source_timestamp_ns) {
        std::lock_guard<std::mutex> l(latency_mutex);
        latency.add(stamps.reception_timestamp_ns - stamps.source_timestamp_ns);
      }
      accept(buffer, stamps);
    }
  }
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) override {
    state.set(s.current_count);
  }
  void on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& s) override {
    state.lost = static_cast<std::uint64_t>(s.total_count);
  }
  void on_requested_incompatible_qos(fdds::DataReader*, const fdds::RequestedIncompatibleQosStatus& s) override {
    ++state.incompatible;
    participant->report_incompatible(dds_name, false, local_qos, s.last_policy_id);
  }
};

ReaderCore::ReaderCore(Participant& participant, std::string_view topic_key, const msg::TypeEntry& type,
                       const EndpointOptions& options, Callback callback)
    : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  r.participant = &participant.impl();
  r.info = &checked_topic(topic_key, type);
  r.dds_name = r.info->dds_name + options.topic_suffix;
  r.profile = options.qos_profile.empty() ? r.info->qos_profile : options.qos_profile;
  r.callback = std::move(callback);
  r.type_support = fdds::TypeSupport(type.create_type_support());
  r.buffer = r.type_support->createData();
  fdds::DataReaderQos qos;
  if (r.participant->subscriber->get_datareader_qos_from_profile(r.profile, qos) != ReturnCode_t::RETCODE_OK) {
    r.type_support->deleteData(r.buffer);
    throw std::runtime_error("topic '" + r.dds_name + "': data_reader profile '" + r.profile + "' not found in '" +
                             r.participant->qos_file + "'");
  }
  if (options.in_write_order) qos.data_sharing().off();
  r.local_qos = summary(qos.reliability().kind, qos.durability().kind, deadline_of(*r.info), qos.history().depth, true);
  fdds::Topic* topic = r.participant->topic_for(r.dds_name, type);
  r.reader = r.participant->subscriber->create_datareader(topic, qos, &r, fdds::StatusMask::all());
  if (r.reader == nullptr) {
    r.type_support->deleteData(r.buffer);
    throw std::runtime_error("cannot create DataReader on topic '" + r.dds_name + "' with profile '" + r.profile + "'");
  }
  watch_deadline(*r.participant, *r.info, r.state);
  if (qos.durability().kind == fdds::VOLATILE_DURABILITY_QOS) {
    r.sink->deliver = [&r](const void* sample, const SampleInfo& info) { r.accept(sample, info); };
    r.own_prefix = r.reader->guid().guidPrefix;
    r.route = r.participant->route_for(r.dds_name, r.profile);
    r.route->edit([&](LocalRoute::Members& m) { m.sinks.push_back(r.sink); });
  }
  std::lock_guard<std::mutex> lock(r.participant->mutex);
  r.participant->readers.insert(&r);
}

ReaderCore::~ReaderCore() {
  {
    std::lock_guard<std::mutex> lock(impl_->participant->mutex);
    impl_->participant->readers.erase(impl_.get());
  }
  if (impl_->route) {
    impl_->route->edit([&](LocalRoute::Members& m) {
      m.sinks.erase(std::remove(m.sinks.begin(), m.sinks.end(), impl_->sink), m.sinks.end());
    });
  }
  impl_->reader->set_listener(nullptr);
  {
    std::lock_guard<std::mutex> lock(impl_->sink->mutex);  // a running callback finishes first
    impl_->sink->alive = false;
  }
  impl_->participant->subscriber->delete_datareader(impl_->reader);
  impl_->type_support->deleteData(impl_->buffer);
}

int ReaderCore::matched() const { return impl_->state.get(); }
bool ReaderCore::wait_for_matched(int count, double timeout_s) const { return impl_->state.wait(count, timeout_s); }
const TopicInfo& ReaderCore::topic() const { return *impl_->info; }
const std::string& ReaderCore::dds_name() const { return impl_->dds_name; }
EndpointCounters ReaderCore::counters() const { return impl_->state.counters(); }
}  // namespace detail

std::vector<std::string> Participant::writers_short_of_foreign_readers(int count) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<std::string> out;
  for (detail::WriterCore::Impl* w : impl_->writers) {
    if (w->dds_name == w->info->dds_name && w->foreign.load() < count) out.push_back(w->dds_name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> Participant::wait_for_foreign_readers(int count, double timeout_s) const {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {  // polled: start-up only, and the matches come from several listener threads
    std::vector<std::string> short_of = writers_short_of_foreign_readers(count);
    if (short_of.empty() || std::chrono::steady_clock::now() >= until) return short_of;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::vector<ReceptionLatency> Participant::reception_latencies() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<ReceptionLatency> out;
  for (const detail::ReaderCore::Impl* r : impl_->readers) {
    std::lock_guard<std::mutex> l(r->latency_mutex);
    out.push_back({r->dds_name, r->latency.count(), r->latency.percentile_ns(0.50), r->latency.percentile_ns(0.99),
                   r->latency.max_ns()});
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.topic < b.topic; });
  return out;
}
}  // namespace mavstack::dds
