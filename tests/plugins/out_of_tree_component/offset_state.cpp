// Component 'offset_state': the simulator's ground truth as vehicle_state with a constant position offset,
// i.e. a biased position fix (a fault to inject: a motion-capture frame a few centimetres off). In closed
// loop the controller puts the *reported* position on the reference, so the vehicle itself holds
// -offset_W away from it: the hover error measured on ground truth is the offset, axis by axis.
//   reads:  ground_truth (msg::GroundTruth)
//   writes: vehicle_state (msg::VehicleState): p_W + offset_W, the rest as measured, STATE_OK;
//           vehicle_state_decimated (the trajectory service's copy)
// Config: {offset_W: [x, y, z]}: the offset (m), world frame, each within +-1 m; default 0 (truth_state).
#include <array>
#include <cstddef>
#include <memory>

#include <Eigen/Core>

#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/decimated_writer.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/msg/sensors.h"
#include "mavstack/msg/state.h"
#include "mavstack/runtime/component.hpp"

namespace {

using mavstack::config::ConfigNode;
using mavstack::runtime::Component;
using mavstack::runtime::ComponentContext;
using mavstack::runtime::ComponentRegistry;
namespace dds = mavstack::dds;
namespace msg = mavstack::msg;

struct OffsetStateConfig {
  Eigen::Vector3d offset_W{Eigen::Vector3d::Zero()};  // added to the true position (m), world frame
};

OffsetStateConfig load_offset_state_config(const ConfigNode& node) {
  OffsetStateConfig c;
  node.reject_unknown_keys({"offset_W"});
  node.read_optional("offset_W", &c.offset_W);
  node.check((c.offset_W.array().abs() <= 1.0).all(), "offset_W", "each component must be within +-1 m");
  return c;
}

class OffsetStateNode : public Component {
 public:
  OffsetStateNode(const ComponentContext& ctx, const OffsetStateConfig& config)
      : offset_W_(config.offset_W),
        writer_(ctx.participant, "vehicle_state"),
        decimated_writer_(ctx.participant, "vehicle_state_decimated"),
        reader_(ctx.participant, "ground_truth", [this](const msg::GroundTruth& g, const dds::SampleInfo&) {
          on_truth(g);
        }) {}

 private:
  void on_truth(const msg::GroundTruth& g) {  // DDS reader thread (or the plant's, composed)
    msg::VehicleState s;
    s.header().stamp_ns(g.header().stamp_ns());
    s.header().sample_stamp_ns(g.header().stamp_ns());
    std::array<double, 3> p_W = g.p_W();
    for (int i = 0; i < 3; ++i) p_W[static_cast<std::size_t>(i)] += offset_W_[i];
    s.p_W(p_W);
    s.v_W(g.v_W());
    s.q_WB(g.q_WB());
    s.w_B(g.w_B());
    s.a_W(g.a_W());
    s.status_flags(msg::STATE_OK);
    writer_.publish(s);
    decimated_writer_.offer(s);
  }

  const Eigen::Vector3d offset_W_;
  dds::Writer<msg::VehicleState> writer_;
  dds::DecimatedWriter<msg::VehicleState> decimated_writer_;  // reader thread only
  dds::Reader<msg::GroundTruth> reader_;                      // last: its callback uses the writers
};

std::unique_ptr<Component> make_offset_state(const ComponentContext& ctx, const OffsetStateConfig& config) {
  return std::make_unique<OffsetStateNode>(ctx, config);
}

void register_offset_state(ComponentRegistry& registry) {
  registry.add("offset_state", "ground truth plus a constant position offset as vehicle_state (fault injection)",
               &load_offset_state_config, &make_offset_state);
}

}  // namespace

MAVSTACK_COMPONENT_PLUGIN(register_offset_state)
