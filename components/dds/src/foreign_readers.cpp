// Readers of another DDS implementation (observers such as the Cyclone DDS recorder), counted per writer.
#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/common/InstanceHandle.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "writer_core.hpp"

namespace mavstack::dds {
namespace detail {
void count_foreign_reader(const fdds::PublicationMatchedStatus& s, std::atomic<int>& foreign) {
  // Called once per match or unmatch, naming that reader: its GUID prefix starts with its vendor id.
  const frtps::rtps::GUID_t reader = frtps::rtps::iHandle2GUID(s.last_subscription_handle);
  if (reader.guidPrefix.value[0] != frtps::rtps::c_VendorId_eProsima[0] ||
      reader.guidPrefix.value[1] != frtps::rtps::c_VendorId_eProsima[1]) {
    foreign += s.current_count_change;
  }
}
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
}  // namespace mavstack::dds
