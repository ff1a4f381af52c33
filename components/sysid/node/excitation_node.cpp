#include "excitation_node.hpp"

#include <atomic>
#include <limits>

#include "mavstack/common/log.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/msg/control.h"
#include "mavstack/msg/status.h"

namespace mavstack::sysid {
ExcitationNodeConfig load_excitation_node_config(const config::ConfigNode& node) {
  node.reject_unknown_keys({"excitation_file", "phase", "output_suffix"});
  ExcitationNodeConfig c;
  c.excitation_file = node.resolve_path(node.read_required<std::string>("excitation_file"));
  c.scenario = load_excitation_file(c.excitation_file);
  node.read_optional("phase", &c.phase);
  node.check(!c.phase.empty(), "phase", "must not be empty");
  node.read_optional("output_suffix", &c.output_suffix);
  node.check(!c.output_suffix.empty() && c.output_suffix.front() == '/', "output_suffix",
             "must start with '/' (a second instance of rate_thrust_command)");
  return c;
}

namespace {
class ExcitationNode : public runtime::Component {
 public:
  ExcitationNode(const runtime::ComponentContext& ctx, const ExcitationNodeConfig& config)
      : name_(ctx.instance_name),
        config_(config),
        writer_(ctx.participant, "rate_thrust_command", dds::EndpointOptions{config.output_suffix, ""}),
        phase_reader_(ctx.participant, "flight_phase",
                      [this](const msg::FlightPhase& p, const dds::SampleInfo&) {
                        if (p.name().to_string() != config_.phase) return;
                        start_ns_ = p.start_ns();
                        end_ns_ = p.end_ns();
                        log::info(name_, "excitation in phase '" + config_.phase + "' from t = " +
                                             std::to_string(static_cast<double>(p.start_ns()) * 1e-9) + " s");
                      }),
        command_reader_(ctx.participant, "rate_thrust_command",
                        [this](const msg::RateThrustCommand& c, const dds::SampleInfo&) { on_command(c); }) {}

  runtime::ComponentHealth health() const override {
    runtime::ComponentHealth h;
    h.counters = {{"commands", commands_.load()}, {"excited", excited_.load()}};
    return h;
  }

 private:
  void on_command(const msg::RateThrustCommand& c) {
    msg::RateThrustCommand out = c;
    const std::uint64_t stamp = c.header().stamp_ns();
    const std::uint64_t start = start_ns_.load(), end = end_ns_.load();
    const double t = stamp >= start ? static_cast<double>(stamp - start) * 1e-9 : -1.0;
    // Fallback commands (no valid state) are passed on untouched: never excite a vehicle the loop lost.
    if (t >= 0.0 && stamp < end && t <= config_.scenario.duration_s && (c.status_flags() & msg::CONTROL_FALLBACK) == 0u) {
      const Eigen::Vector3d w = excitation_rate_B(config_.scenario, t);
      out.w_cmd_B({c.w_cmd_B()[0] + w.x(), c.w_cmd_B()[1] + w.y(), c.w_cmd_B()[2] + w.z()});
      out.thrust_m_s2(c.thrust_m_s2() + excitation_thrust_offset(config_.scenario, t));
      ++excited_;
    }
    ++commands_;
    writer_.write(out);  // the outer loop's header (stamps, seq) kept: the rate loop answers by stamp
  }

  std::string name_;
  ExcitationNodeConfig config_;
  std::atomic<std::uint64_t> start_ns_{std::numeric_limits<std::uint64_t>::max()}, end_ns_{0};
  std::atomic<std::uint64_t> commands_{0}, excited_{0};
  dds::Writer<msg::RateThrustCommand> writer_;
  dds::Reader<msg::FlightPhase> phase_reader_;  // readers last: destroyed first
  dds::Reader<msg::RateThrustCommand> command_reader_;
};
}  // namespace

std::unique_ptr<runtime::Component> make_excitation_node(const runtime::ComponentContext& context,
                                                         const ExcitationNodeConfig& config) {
  return std::make_unique<ExcitationNode>(context, config);
}
}  // namespace mavstack::sysid
