// A component plugin whose registration throws half-way (one type registered twice): the host must keep
// none of its types.
#include <memory>

#include "mavstack/config/config_node.hpp"
#include "mavstack/runtime/component.hpp"

namespace {
struct Empty {};
Empty load_empty(const mavstack::config::ConfigNode&) { return {}; }
std::unique_ptr<mavstack::runtime::Component> make_empty(const mavstack::runtime::ComponentContext&, const Empty&) {
  return std::make_unique<mavstack::runtime::Component>();
}
void register_twice(mavstack::runtime::ComponentRegistry& registry) {
  registry.add("twice_a", "first", &load_empty, &make_empty);
  registry.add("twice_a", "again", &load_empty, &make_empty);
}
}  // namespace

MAVSTACK_COMPONENT_PLUGIN(register_twice)
