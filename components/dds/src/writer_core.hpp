#pragma once
// WriterCore::Impl: one Fast DDS DataWriter and, on a volatile topic, its place on the local route.
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/rtps/common/Time_t.h>

#include <atomic>
#include <memory>
#include <string>

#include "endpoint_state.hpp"
#include "local_route.hpp"
#include "participant_impl.hpp"

namespace mavstack::dds::detail {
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
  std::atomic<int> foreign{0};  // matched readers of another DDS implementation (foreign_readers.cpp)

  bool dds_write(const void* sample, const frtps::rtps::Time_t& source_timestamp);
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override;
  void on_offered_incompatible_qos(fdds::DataWriter*, const fdds::OfferedIncompatibleQosStatus& s) override;
};

/// Adds one match or unmatch to `foreign` if it names a reader of another DDS implementation.
void count_foreign_reader(const fdds::PublicationMatchedStatus& s, std::atomic<int>& foreign);
}  // namespace mavstack::dds::detail
