#pragma once
// ReaderCore::Impl: one Fast DDS DataReader and, on a volatile topic, its sink on the local route.
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/common/Guid.h>

#include <memory>
#include <mutex>
#include <string>

#include "endpoint_state.hpp"
#include "local_route.hpp"
#include "mavstack/common/latency_stats.hpp"
#include "participant_impl.hpp"

namespace mavstack::dds::detail {
struct ReaderCore::Impl : public fdds::DataReaderListener {
  Participant::Impl* participant;
  const TopicInfo* info;
  std::string dds_name;
  std::string profile;
  std::string local_qos;
  fdds::Topic* topic{nullptr};
  fdds::DataReader* reader{nullptr};
  fdds::DataReaderQos qos;  // as created (recreated with data sharing off, see reader_core.cpp)
  fdds::TypeSupport type_support;
  void* buffer{nullptr};  // one sample, reused by the listener thread
  Callback callback;
  std::shared_ptr<LocalSink> sink{std::make_shared<LocalSink>()};  // its mutex guards buffer and callback
  std::shared_ptr<LocalRoute> route;                                 // null: DDS only
  frtps::rtps::GuidPrefix_t own_prefix;                              // this participant's
  bool listener_below_process_priority{false};                       // EndpointOptions
  MatchState state;
  mutable std::mutex latency_mutex;      // a leaf lock: taken under sink->mutex or the participant's
  LatencyHistogram latency{5'000'000};  // DDS deliveries only (reception_latency.cpp)

  bool data_sharing() const { return qos.data_sharing().kind() != fdds::OFF; }
  void recreate_without_data_sharing();  // not while samples flow: at start-up
  void accept(const void* sample, const SampleInfo& sample_info);  // sink->mutex held
  void on_data_available(fdds::DataReader* r) override;
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) override;
  void on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& s) override;
  void on_requested_incompatible_qos(fdds::DataReader*, const fdds::RequestedIncompatibleQosStatus& s) override;
};
}  // namespace mavstack::dds::detail
