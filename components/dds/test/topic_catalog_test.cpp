// The topic table compiled in from idl/topics.yaml and the QoS each topic gets from the profiles file
// (read with Fast DDS's XML parser; no participant, no domain).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "mavstack/dds/participant.hpp"
#include "mavstack/dds/topic_catalog.hpp"
#include "mavstack/msg/type_table.hpp"

namespace mavstack {
namespace {
// Every topic of idl/topics.yaml names a known type and a profile the XML file defines.
TEST(TopicCatalog, EveryTopicHasKnownTypeAndProfile) {
  const auto& topics = dds::TopicCatalog::builtin().topics();
  ASSERT_GE(topics.size(), 13u);
  std::set<std::string> types;
  for (const auto& t : topics) {
    ASSERT_NE(msg::find_type(t.type), nullptr) << t.key;
    EXPECT_NO_THROW(dds::describe_topic_qos(t)) << t.key;
    types.insert(t.type);
  }
  for (const auto& e : msg::type_table()) EXPECT_EQ(types.count(e.name), 1u) << e.name << " has no topic";
}

// The 1 kHz control topics are best effort keep-last 1 volatile with a deadline of a few periods;
// the trajectory is reliable, transient local, keep-last 1: a controller that joins late gets the newest.
TEST(TopicCatalog, QosContractOfControlAndTrajectoryTopics) {
  for (const char* key : {"imu", "vehicle_state", "rate_thrust_command", "angular_accel_thrust", "rotor_command"}) {
    const dds::TopicInfo& t = dds::TopicCatalog::builtin().get(key);
    EXPECT_EQ(t.rate_hz, 1000.0) << key;
    EXPECT_GT(t.deadline_s(), 0.0) << key;
    EXPECT_LE(t.deadline_s(), 0.05) << key;
    const std::string qos = dds::describe_topic_qos(t);
    EXPECT_NE(qos.find("BEST_EFFORT"), std::string::npos) << qos;
    EXPECT_NE(qos.find("VOLATILE"), std::string::npos) << qos;
    EXPECT_NE(qos.find("KEEP_LAST 1}"), std::string::npos) << qos;
  }
  const std::string traj = dds::describe_topic_qos(dds::TopicCatalog::builtin().get("trajectory"));
  EXPECT_NE(traj.find("RELIABLE"), std::string::npos) << traj;
  EXPECT_NE(traj.find("TRANSIENT_LOCAL"), std::string::npos) << traj;
  EXPECT_NE(traj.find("KEEP_LAST 1}"), std::string::npos) << traj;
  const std::string pose = dds::describe_topic_qos(dds::TopicCatalog::builtin().get("pose"));
  EXPECT_NE(pose.find("BEST_EFFORT"), std::string::npos) << pose;
  for (const char* key : {"trajectory_request", "trajectory_reply", "status"}) {
    EXPECT_NE(dds::describe_topic_qos(dds::TopicCatalog::builtin().get(key)).find("RELIABLE"), std::string::npos);
  }
}
}  // namespace
}  // namespace mavstack
