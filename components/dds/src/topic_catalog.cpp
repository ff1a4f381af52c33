#include "mavstack/dds/topic_catalog.hpp"

#include <stdexcept>

#include "mavstack/config/config_node.hpp"
#include "mavstack/msg/embedded.hpp"
#include "mavstack/msg/type_table.hpp"

namespace mavstack::dds {
TopicCatalog TopicCatalog::parse(const config::ConfigNode& root) {
  root.reject_unknown_keys({"topics"});
  const config::ConfigNode topics = root.child("topics");
  if (!topics.is_map()) topics.fail("expected a map of topics");
  TopicCatalog catalog;
  for (const std::string& key : topics.keys()) {
    const config::ConfigNode node = topics.child(key);
    node.reject_unknown_keys({"dds_name", "type", "qos", "rate_hz", "deadline_periods", "from", "to"});
    TopicInfo info;
    info.key = key;
    info.dds_name = node.read_required<std::string>("dds_name");
    info.type = node.read_required<std::string>("type");
    info.qos_profile = node.read_required<std::string>("qos");
    info.rate_hz = node.read_required<double>("rate_hz");
    node.read_optional("deadline_periods", &info.deadline_periods);
    node.read_optional("from", &info.from);
    node.read_optional("to", &info.to);
    node.check(msg::find_type(info.type) != nullptr, "type", "unknown type '" + info.type + "'");
    node.check(info.rate_hz >= 0.0, "rate_hz", "must be >= 0");
    node.check(info.deadline_periods >= 0.0, "deadline_periods", "must be >= 0");
    node.check(info.deadline_periods == 0.0 || info.rate_hz > 0.0, "deadline_periods",
               "a deadline needs a nominal rate_hz > 0");
    for (const TopicInfo& other : catalog.topics_) {
      node.check(other.dds_name != info.dds_name, "dds_name",
                 "'" + info.dds_name + "' is already the DDS name of topic '" + other.key + "'");
    }
    catalog.topics_.push_back(std::move(info));
  }
  return catalog;
}

const TopicCatalog& TopicCatalog::builtin() {
  static const TopicCatalog catalog =
      parse(config::ConfigNode::load_string(msg::embedded::k_topics_yaml, "idl/topics.yaml"));
  return catalog;
}

const TopicInfo* TopicCatalog::find(std::string_view key) const {
  for (const TopicInfo& t : topics_) {
    if (t.key == key) return &t;
  }
  return nullptr;
}

const TopicInfo& TopicCatalog::get(std::string_view key) const {
  if (const TopicInfo* t = find(key)) return *t;
  std::string known;
  for (const TopicInfo& t : topics_) known += (known.empty() ? "" : ", ") + t.key;
  throw std::invalid_argument("unknown topic '" + std::string(key) + "' (known: " + known + ")");
}
}  // namespace mavstack::dds
