#include "truth_state_node.hpp"

#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/decimated_writer.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/msg/sensors.h"
#include "mavstack/msg/state.h"

namespace mavstack::sim {
TruthStateConfig load_truth_state_config(const config::ConfigNode& node) {
  node.reject_unknown_keys({});
  return {};
}

namespace {
class TruthStateNode : public runtime::Component {
 public:
  explicit TruthStateNode(const runtime::ComponentContext& ctx)
      : writer_(ctx.participant, "vehicle_state"),
        decimated_writer_(ctx.participant, "vehicle_state_decimated"),
        reader_(ctx.participant, "ground_truth", [this](const msg::GroundTruth& g, const dds::SampleInfo&) {
          msg::VehicleState s;
          s.header().stamp_ns(g.header().stamp_ns());
          s.header().sample_stamp_ns(g.header().stamp_ns());
          s.p_W(g.p_W());
          s.v_W(g.v_W());
          s.q_WB(g.q_WB());
          s.w_B(g.w_B());
          s.a_W(g.a_W());
          s.status_flags(msg::STATE_OK);
          writer_.publish(s);
          decimated_writer_.offer(s);
        }) {}

 private:
  dds::Writer<msg::VehicleState> writer_;
  dds::DecimatedWriter<msg::VehicleState> decimated_writer_;  // reader thread only
  dds::Reader<msg::GroundTruth> reader_;
};
}  // namespace

std::unique_ptr<runtime::Component> make_truth_state_node(const runtime::ComponentContext& context,
                                                          const TruthStateConfig&) {
  return std::make_unique<TruthStateNode>(context);
}
}  // namespace mavstack::sim
