#include "fault_detection_node.hpp"

#include <cmath>
#include <cstdio>
#include <mutex>

#include "mavstack/allocation/geometry_registry.hpp"
#include "mavstack/common/eigen_arrays.hpp"
#include "mavstack/common/log.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/msg/control.h"
#include "mavstack/msg/sensors.h"

namespace mavstack::fault_detection {
FaultDetectionNodeConfig load_fault_detection_node_config(const config::ConfigNode& node) {
  node.reject_unknown_keys({"vehicle", "detector"});
  FaultDetectionNodeConfig c;
  c.vehicle_file = node.resolve_path(node.read_required<std::string>("vehicle"));
  c.setup = allocation::load_allocation_file(c.vehicle_file, &allocation::process_geometry_registry());
  if (node.has("detector")) {
    const config::ConfigNode d = node.child("detector");
    RotorFdiConfig& f = c.detector;
    d.reject_unknown_keys({"filter_cutoff_hz", "loss_threshold", "loss_persistence_s", "min_explained",
                           "model_error_fraction", "bias_time_constant_s", "stop_threshold", "stop_persistence_s",
                           "stop_min_expected_rad_s"});
    d.read_optional_in_range("filter_cutoff_hz", &f.filter_cutoff_hz, 1.0, 200.0, "Hz");
    d.read_optional_in_range("loss_threshold", &f.loss_threshold, 0.05, 1.0, "");
    d.read_optional_in_range("loss_persistence_s", &f.loss_persistence_s, 0.0, 1.0, "s");
    d.read_optional_in_range("min_explained", &f.min_explained, 0.0, 1.0, "");
    d.read_optional_in_range("model_error_fraction", &f.model_error_fraction, 0.0, 1.0, "");
    d.read_optional_in_range("bias_time_constant_s", &f.bias_time_constant_s, 0.0, 100.0, "s");
    d.read_optional_in_range("stop_threshold", &f.stop_threshold, 0.05, 0.95, "");
    d.read_optional_in_range("stop_persistence_s", &f.stop_persistence_s, 0.0, 1.0, "s");
    d.read_optional_in_range("stop_min_expected_rad_s", &f.stop_min_expected_rad_s, 0.0, 10000.0, "rad/s");
  }
  return c;
}

namespace {
RotorSpeedsSample speeds_of(const msg::StampHeader& h, unsigned short count, const std::array<double, 8>& n) {
  RotorSpeedsSample s;
  s.stamp_ns = h.stamp_ns();
  s.seq = h.seq();
  s.speed_rad_s.resize(std::min<int>(count, 8));
  for (int i = 0; i < s.speed_rad_s.size(); ++i) s.speed_rad_s[i] = n[static_cast<std::size_t>(i)];
  return s;
}

const char* kind_name(FaultKind k) { return k == FaultKind::kMotorStopped ? "motor stopped" : "thrust lost"; }

class FaultDetectionNode : public runtime::Component {
 public:
  FaultDetectionNode(const runtime::ComponentContext& ctx, const FaultDetectionNodeConfig& config)
      : name_(ctx.instance_name),
        core_(allocation::make_allocator(config.setup), config.setup.vehicle, config.detector),  // copies A, k
        failures_writer_(ctx.participant, "rotor_failures"),
        command_reader_(ctx.participant, "rotor_command",
                        [this](const msg::RotorCommand& c, const dds::SampleInfo&) {
                          std::lock_guard<std::mutex> lock(mutex_);
                          after(core_.on_rotor_command(speeds_of(c.header(), c.rotor_count(), c.speed_rad_s())));
                        }),
        speeds_reader_(ctx.participant, "rotor_speeds",
                       [this](const msg::RotorSpeeds& s, const dds::SampleInfo&) {
                         std::lock_guard<std::mutex> lock(mutex_);
                         after(core_.on_rotor_speeds(speeds_of(s.header(), s.rotor_count(), s.speed_rad_s())));
                       }),
        imu_reader_(ctx.participant, "imu", [this](const msg::ImuSample& m, const dds::SampleInfo&) {
          ImuSample s;
          s.stamp_ns = m.header().stamp_ns();
          s.seq = m.header().seq();
          s.w_B = to_eigen(m.gyro_B());
          s.f_B = to_eigen(m.accel_B());
          std::lock_guard<std::mutex> lock(mutex_);
          after(core_.on_imu(s));
        }) {}

  runtime::ComponentHealth health() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    runtime::ComponentHealth h;
    const RotorFdiCounters c = core_.counters();
    const NominalStatistics& n = core_.nominal();
    h.counters = {{"detections", core_.detections().size()},
                  {"imu_gaps", c.imu_gaps},
                  {"stale_speeds", c.stale_speeds},
                  // The largest nominal statistics in thousandths: margin = threshold / statistic.
                  {"nominal_max_loss_permille", static_cast<std::uint64_t>(std::lround(n.max_loss_fraction * 1000.0))},
                  {"nominal_max_deficit_permille", static_cast<std::uint64_t>(std::lround(n.max_speed_deficit * 1000.0))}};
    append_gate_counters("imu", c.imu, &h.counters);
    append_gate_counters("rotor_speeds", c.speeds, &h.counters, true);
    append_gate_counters("rotor_command", c.command, &h.counters, true);
    if (!core_.detections().empty()) {
      h.level = 1;
      h.message = message_;
    }
    return h;
  }

 private:
  void after(bool declared) {  // mutex_ held
    if (!declared) return;
    const Detection& d = core_.detections().back();
    char text[160];
    std::snprintf(text, sizeof text, "rotor %d: %s (%.2f) at %.3f s", d.rotor_index + 1, kind_name(d.kind), d.fraction,
                  static_cast<double>(d.stamp_ns) * 1e-9);
    message_ = text;
    log::warn(name_, message_ + "; rotor_failures published");
    msg::RotorFailureSet f;
    f.header().stamp_ns(d.stamp_ns);
    f.header().sample_stamp_ns(d.stamp_ns);
    f.rotor_count(static_cast<unsigned short>(core_.rotor_count()));
    for (int i = 0; i < core_.rotor_count(); ++i) f.failed()[static_cast<std::size_t>(i)] = core_.failed_rotors()[static_cast<std::size_t>(i)];
    failures_writer_.publish(f);
  }

  std::string name_;
  mutable std::mutex mutex_;  // the three readers' threads share the core
  RotorFdi core_;
  std::string message_;
  dds::Writer<msg::RotorFailureSet> failures_writer_;
  dds::Reader<msg::RotorCommand> command_reader_;  // readers last: destroyed first
  dds::Reader<msg::RotorSpeeds> speeds_reader_;
  dds::Reader<msg::ImuSample> imu_reader_;
};
}  // namespace

std::unique_ptr<runtime::Component> make_fault_detection_node(const runtime::ComponentContext& context,
                                                              const FaultDetectionNodeConfig& config) {
  return std::make_unique<FaultDetectionNode>(context, config);
}
}  // namespace mavstack::fault_detection
