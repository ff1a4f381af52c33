// Reader core: samples from DDS (the listener thread) and from local writers (their threads).
#include "reader_core.hpp"

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <stdexcept>
#include <vector>

#include "dds_clock.hpp"
#include "mavstack/common/scheduling.hpp"
#include "qos_report.hpp"

namespace mavstack::dds::detail {
namespace {
// Once per thread: a listener thread that several such readers share is moved down by the first of them
// only. Never in a writer's thread (local delivery), which keeps its own priority.
void lower_listener_thread_once() {
  static thread_local bool lowered = false;
  if (lowered || in_local_delivery()) return;
  lowered = true;
  scheduling::lower_thread_realtime_priority();
}
}  // namespace

void ReaderCore::Impl::accept(const void* sample, const SampleInfo& sample_info) {
  ++state.samples;
  state.deadline.note_sample();
  callback(sample, sample_info);
}

void ReaderCore::Impl::recreate_without_data_sharing() {
  reader->set_listener(nullptr);
  {
    std::lock_guard<std::mutex> lock(sink->mutex);  // a running callback finishes first
    participant->subscriber->delete_datareader(reader);
    qos.data_sharing().off();
    reader = participant->subscriber->create_datareader(topic, qos, this, fdds::StatusMask::all());
  }
  if (reader == nullptr) {
    throw std::runtime_error("cannot recreate DataReader on topic '" + dds_name + "' without data sharing");
  }
}

void ReaderCore::Impl::on_data_available(fdds::DataReader* r) {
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
    if (listener_below_process_priority) lower_listener_thread_once();
    accept(buffer, stamps);
  }
}

void ReaderCore::Impl::on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) {
  state.set(s.current_count);
}

void ReaderCore::Impl::on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& s) {
  state.lost = static_cast<std::uint64_t>(s.total_count);
}

void ReaderCore::Impl::on_requested_incompatible_qos(fdds::DataReader*, const fdds::RequestedIncompatibleQosStatus& s) {
  ++state.incompatible;
  participant->report_incompatible(dds_name, false, local_qos, s.last_policy_id);
}

ReaderCore::ReaderCore(Participant& participant, std::string_view topic_key, const msg::TypeEntry& type,
                       const EndpointOptions& options, Callback callback)
    : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  r.participant = &participant.impl();
  r.info = &checked_topic(topic_key, type);
  r.dds_name = r.info->dds_name + options.topic_suffix;
  r.profile = options.qos_profile.empty() ? r.info->qos_profile : options.qos_profile;
  r.listener_below_process_priority = options.listener_below_process_priority;
  r.callback = std::move(callback);
  r.type_support = fdds::TypeSupport(type.create_type_support());
  r.buffer = r.type_support->createData();
  fdds::DataReaderQos& qos = r.qos;
  if (r.participant->subscriber->get_datareader_qos_from_profile(r.profile, qos) != ReturnCode_t::RETCODE_OK) {
    r.type_support->deleteData(r.buffer);
    throw std::runtime_error("topic '" + r.dds_name + "': data_reader profile '" + r.profile + "' not found in '" +
                             r.participant->qos_file + "'");
  }
  // The readers of one topic in one participant agree on data sharing: Fast DDS 2.9 hands a network DATA
  // sent to the participant (for a reader without data sharing) to every matched reader of it, and a
  // data-sharing reader aborts on it (ReaderPool::get_payload assertion). Composed in one process, the
  // estimator's ordered imu reader and the rate loop's would otherwise disagree. The earlier readers of
  // the topic are recreated without it if needed (at start-up, when components create their readers).
  std::vector<Impl*> to_recreate;
  {
    std::lock_guard<std::mutex> lock(r.participant->mutex);
    bool off = options.in_write_order || qos.data_sharing().kind() == fdds::OFF;
    for (Impl* other : r.participant->readers) {
      if (other->dds_name == r.dds_name && !other->data_sharing()) off = true;
    }
    if (off) {
      qos.data_sharing().off();
      for (Impl* other : r.participant->readers) {
        if (other->dds_name == r.dds_name && other->data_sharing()) to_recreate.push_back(other);
      }
    }
  }
  for (Impl* other : to_recreate) other->recreate_without_data_sharing();
  r.local_qos = summary(qos.reliability().kind, qos.durability().kind, deadline_of(*r.info), qos.history().depth, true);
  r.topic = r.participant->topic_for(r.dds_name, type);
  r.reader = r.participant->subscriber->create_datareader(r.topic, qos, &r, fdds::StatusMask::all());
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
}  // namespace mavstack::dds::detail
