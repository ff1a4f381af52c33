#include "truth_state_node.hpp"

#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/decimated_writer.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/msg/sensors.h"
#include "mavstack/msg/state.h"
#include "mavstack/runtime/step_responder.hpp"

#include <mutex>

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
        answers_(writer_),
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
          std::lock_guard<std::mutex> lock(mutex_);
          if (answers_.answered(g.header().stamp_ns())) return;
          answers_.answer(g.header().stamp_ns(), s);
          decimated_writer_.offer(s);
        }),
        // Lockstep: the plant asks for a step again by re-sending its IMU sample (not its ground truth); the
        // state of that step is sent again, in case it was the sample lost.
        imu_reader_(ctx.participant, "imu", [this](const msg::ImuSample& imu, const dds::SampleInfo&) {
          if (imu.lockstep_attempt() == 0) return;
          std::lock_guard<std::mutex> lock(mutex_);
          answers_.repeat(imu.header().stamp_ns());
        }) {}

 private:
  std::mutex mutex_;  // guards answers_ and decimated_writer_
  dds::Writer<msg::VehicleState> writer_;
  runtime::StepResponder<msg::VehicleState> answers_;
  dds::DecimatedWriter<msg::VehicleState> decimated_writer_;
  dds::Reader<msg::GroundTruth> reader_;  // readers last: destroyed first
  dds::Reader<msg::ImuSample> imu_reader_;
};
}  // namespace

std::unique_ptr<runtime::Component> make_truth_state_node(const runtime::ComponentContext& context,
                                                          const TruthStateConfig&) {
  return std::make_unique<TruthStateNode>(context);
}
}  // namespace mavstack::sim
