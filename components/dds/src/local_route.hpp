#pragma once
// In-process delivery between the endpoints of one participant (one process, so the components composed in
// it): a writer calls its local readers' callbacks directly, in its own thread, so a chain of composed
// components runs as nested calls without serialization, and the DDS writes (recorder, other processes)
// come after the whole chain has answered (DeferredWrite). Each DDS sample carries the time the component
// published it as source timestamp. Readers drop the DDS copies of samples they already got.
// Only volatile topics, and only between endpoints with the same QoS profile (they would match in DDS too):
// a late-joining reader of a transient-local topic needs the DDS history.
#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/common/Time_t.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "mavstack/dds/endpoint.hpp"

namespace mavstack::dds {
namespace frtps = eprosima::fastrtps;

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
extern thread_local ThreadDelivery t_delivery;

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
}  // namespace mavstack::dds
