#include "rate_control_node.hpp"

#include <atomic>
#include <mutex>

#include "mavstack/dds/endpoint.hpp"
#include "mavstack/rate_control/rate_controller.hpp"
#include "rate_control_conversions.hpp"

namespace mavstack::rate_control {
namespace {
class RateControlNode : public runtime::Component {
 public:
  RateControlNode(const runtime::ComponentContext& ctx, const RateControllerConfig& config)
      : core_(config),
        watchdog_(config),
        output_writer_(ctx.participant, "angular_accel_thrust"),
        command_reader_(ctx.participant, "rate_thrust_command",
                        [this](const msg::RateThrustCommand& c, const dds::SampleInfo&) {
                          std::lock_guard<std::mutex> lock(mutex_);
                          command_ = to_core(c);
                        }),
        state_reader_(ctx.participant, "vehicle_state",
                      [this](const msg::VehicleState& s, const dds::SampleInfo&) {
                        std::lock_guard<std::mutex> lock(mutex_);
                        terms_ = estimator_terms(s);
                      }),
        imu_reader_(ctx.participant, "imu", [this](const msg::ImuSample& imu, const dds::SampleInfo&) { on_imu(imu); }) {}

  runtime::ComponentHealth health() const override {
    runtime::ComponentHealth h;
    h.counters = {{"updates", updates_.load()}, {"fallbacks", fallbacks_.load()}};
    if (fallbacks_.load() > 0) {
      h.level = 1;
      h.message = "fallback (stale or missing rate command) used";
    }
    return h;
  }

 private:
  void on_imu(const msg::ImuSample& imu) {
    StampedRateCommand command;
    EstimatorTerms terms;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      command = command_;
      terms = terms_;
    }
    const std::uint64_t stamp = imu.header().stamp_ns();
    const CommandSelection selected =
        terms.present ? watchdog_.select(command, stamp, terms.q_WB) : watchdog_.select(command, stamp);
    const RateOutput out = core_.update(selected.command, corrected_rates(imu, terms));
    const bool fallback = selected.fallback() || out.fallback;
    if (fallback) ++fallbacks_;
    msg::AngularAccelThrust m = to_msg(out, imu.header(), fallback);
    output_writer_.publish(m);
    ++updates_;
  }

  RateController core_;
  CommandWatchdog watchdog_;
  std::mutex mutex_;
  StampedRateCommand command_;  // guarded by mutex_
  EstimatorTerms terms_;        // guarded by mutex_
  std::atomic<std::uint64_t> updates_{0}, fallbacks_{0};
  dds::Writer<msg::AngularAccelThrust> output_writer_;
  dds::Reader<msg::RateThrustCommand> command_reader_;  // readers last: destroyed first
  dds::Reader<msg::VehicleState> state_reader_;
  dds::Reader<msg::ImuSample> imu_reader_;
};
}  // namespace

std::unique_ptr<runtime::Component> make_rate_control_node(const runtime::ComponentContext& context,
                                                           const RateControllerConfig& config) {
  return std::make_unique<RateControlNode>(context, config);
}
}  // namespace mavstack::rate_control
