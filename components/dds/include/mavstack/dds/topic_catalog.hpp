#pragma once
// The topic table of idl/topics.yaml, compiled in: every topic once with its DDS name, type, QoS profile
// and nominal rate. Writers and readers name topics by key, so the two sides cannot disagree.
#include <string>
#include <string_view>
#include <vector>

namespace mavstack::config {
class ConfigNode;
}

namespace mavstack::dds {
struct TopicInfo {
  std::string key;          // e.g. "imu"
  std::string dds_name;     // e.g. "mavstack/imu"
  std::string type;         // e.g. "mavstack::msg::ImuSample"
  std::string qos_profile;  // data_writer / data_reader profile name in the XML profiles file
  double rate_hz{0.0};      // nominal rate; 0 for event-driven topics
  double deadline_periods{0.0};  // deadline (monitored by the runtime) in nominal periods; 0: none
  std::string from;
  std::string to;

  /// The deadline derived from the rate (s), or 0 for none.
  double deadline_s() const { return rate_hz > 0.0 && deadline_periods > 0.0 ? deadline_periods / rate_hz : 0.0; }
};

class TopicCatalog {
 public:
  /// The compiled-in idl/topics.yaml (parsed and validated once).
  static const TopicCatalog& builtin();
  /// @throws config::ConfigError for a malformed table or an unknown type.
  static TopicCatalog parse(const config::ConfigNode& root);

  /// @throws std::invalid_argument naming the unknown key and listing the known ones.
  const TopicInfo& get(std::string_view key) const;
  const TopicInfo* find(std::string_view key) const;
  const std::vector<TopicInfo>& topics() const { return topics_; }

 private:
  std::vector<TopicInfo> topics_;
};
}  // namespace mavstack::dds
