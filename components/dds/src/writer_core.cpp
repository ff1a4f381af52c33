// Writer core: DDS writes, local delivery on the writer's thread, the writes it defers.
#include "writer_core.hpp"

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/rtps/common/WriteParams.h>

#include <stdexcept>
#include <vector>

#include "dds_clock.hpp"
#include "qos_report.hpp"

namespace mavstack::dds::detail {
bool WriterCore::Impl::dds_write(const void* sample, const frtps::rtps::Time_t& source_timestamp) {
  frtps::rtps::WriteParams params;
  params.source_timestamp(source_timestamp);
  const bool ok = writer->write(const_cast<void*>(sample), params);
  if (ok) ++state.samples;
  return ok;
}

void WriterCore::Impl::on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) {
  count_foreign_reader(s, foreign);
  state.set(s.current_count);
}

void WriterCore::Impl::on_offered_incompatible_qos(fdds::DataWriter*, const fdds::OfferedIncompatibleQosStatus& s) {
  ++state.incompatible;
  participant->report_incompatible(dds_name, true, local_qos, s.last_policy_id);
}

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
}  // namespace mavstack::dds::detail
