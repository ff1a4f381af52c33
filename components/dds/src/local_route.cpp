#include "local_route.hpp"

#include "participant_impl.hpp"

namespace mavstack::dds {
thread_local ThreadDelivery t_delivery;

bool in_local_delivery() { return t_delivery.depth > 0; }

std::shared_ptr<LocalRoute> Participant::Impl::route_for(const std::string& dds_name, const std::string& profile) {
  std::lock_guard<std::mutex> lock(mutex);
  auto& r = routes[dds_name + '\n' + profile];
  if (!r) r = std::make_shared<LocalRoute>();
  return r;
}
}  // namespace mavstack::dds
