#include <stdexcept>

#include "mavstack/runtime/component.hpp"

namespace mavstack::runtime {
void ComponentRegistry::add_entry(Entry entry) {
  if (find(entry.type) != nullptr) throw std::logic_error("component type '" + entry.type + "' registered twice");
  entries_.push_back(std::move(entry));
}

const ComponentRegistry::Entry* ComponentRegistry::find(std::string_view type) const {
  for (const Entry& e : entries_) {
    if (e.type == type) return &e;
  }
  return nullptr;
}

std::vector<std::string> ComponentRegistry::types() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_) out.push_back(e.type);
  return out;
}

}  // namespace mavstack::runtime
