#include "sysid_node.hpp"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>

#include "mavstack/allocation/geometry_registry.hpp"
#include "mavstack/common/log.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/msg/sensors.h"
#include "mavstack/sysid/identification.hpp"
#include "mavstack/sysid/sysid_config.hpp"
#include "sysid_conversions.hpp"

namespace mavstack::sysid {
SysidNodeConfig load_sysid_node_config(const config::ConfigNode& node) {
  node.reject_unknown_keys({"vehicle", "output", "options", "report_period_s", "max_duration_s", "max_pair_age_s"});
  SysidNodeConfig c;
  c.vehicle_file = node.resolve_path(node.read_required<std::string>("vehicle"));
  c.output_file = node.resolve_path(node.read_required<std::string>("output"));
  node.check(!c.output_file.empty(), "output", "must name a file");
  if (node.has("options")) c.options = load_sysid_options(node.child("options"));
  node.read_optional("report_period_s", &c.report_period_s);
  node.read_optional("max_duration_s", &c.max_duration_s);
  node.read_optional("max_pair_age_s", &c.max_pair_age_s);
  node.check(c.report_period_s > 0.0, "report_period_s", "must be > 0");
  node.check(c.max_duration_s > 0.0, "max_duration_s", "must be > 0");
  node.check(c.max_pair_age_s > 0.0, "max_pair_age_s", "must be > 0");
  c.setup = allocation::load_allocation_file(c.vehicle_file, &allocation::process_geometry_registry());
  return c;
}

namespace {
class SysidNode : public runtime::Component {
 public:
  SysidNode(const runtime::ComponentContext& ctx, const SysidNodeConfig& config)
      : name_(ctx.instance_name),
        config_(config),
        core_(make_sysid_estimator(config.setup, config.options)),
        pairer_(static_cast<std::uint64_t>(config.max_pair_age_s * 1e9)),
        speeds_reader_(ctx.participant, "rotor_speeds",
                       [this](const msg::RotorSpeeds& m, const dds::SampleInfo&) { on_speeds(m); }),
        imu_reader_(ctx.participant, "imu", [this](const msg::ImuSample& m, const dds::SampleInfo&) { on_imu(m); }) {}

  void stop() override {
    std::lock_guard<std::mutex> lock(core_mutex_);
    if (stopped_) return;
    stopped_ = true;
    const SysidResult r = core_.result();
    log::info(name_, "final estimates:\n" + format_result(r));
    std::ofstream out(config_.output_file);
    out << lumped_vehicle_yaml(config_.setup.vehicle, r, "from " + config_.vehicle_file);
    if (!out) {
      log::error(name_, "cannot write " + config_.output_file);
      write_failed_ = true;
    } else {
      log::info(name_, "identified vehicle written to " + config_.output_file);
    }
  }

  runtime::ComponentHealth health() const override {
    runtime::ComponentHealth h;
    h.counters = {{"imu", imu_.load()}, {"paired", paired_.load()}, {"bad_rotor_speeds", bad_speeds_.load()}};
    if (write_failed_.load()) {
      h.level = 2;
      h.message = "cannot write " + config_.output_file;
    } else if (imu_.load() > 0 && paired_.load() == 0) {
      h.level = 1;
      h.message = "no rotor_speeds paired with imu";
    }
    return h;
  }

 private:
  void on_speeds(const msg::RotorSpeeds& m) {
    const std::optional<RotorVector> n = to_core(m);
    if (!n) {
      ++bad_speeds_;
      return;
    }
    std::lock_guard<std::mutex> lock(pair_mutex_);
    pairer_.add_rotor_speeds(m.header().stamp_ns(), *n);
  }

  void on_imu(const msg::ImuSample& m) {
    ++imu_;
    std::optional<SysidSample> sample;
    {
      std::lock_guard<std::mutex> lock(pair_mutex_);
      sample = pairer_.add_imu(m.header().stamp_ns(), Eigen::Vector3d(m.gyro_B()[0], m.gyro_B()[1], m.gyro_B()[2]),
                               Eigen::Vector3d(m.accel_B()[0], m.accel_B()[1], m.accel_B()[2]));
    }
    if (!sample) return;
    ++paired_;
    std::lock_guard<std::mutex> lock(core_mutex_);
    if (stopped_) return;
    if (!have_first_) {
      have_first_ = true;
      first_ns_ = sample->stamp_ns;
      next_report_ns_ = first_ns_ + period_ns();
    }
    const double elapsed_s = static_cast<double>(sample->stamp_ns - first_ns_) * 1e-9;
    if (elapsed_s > config_.options.rest_duration_s + config_.max_duration_s) return;  // frozen: bounded memory
    core_.add(*sample);
    if (sample->stamp_ns >= next_report_ns_) {
      next_report_ns_ += period_ns();
      if (core_.estimating()) log::info(name_, "estimates:\n" + format_result(core_.result()));
    }
  }

  std::uint64_t period_ns() const { return static_cast<std::uint64_t>(config_.report_period_s * 1e9); }

  std::string name_;
  SysidNodeConfig config_;
  std::mutex core_mutex_;  // core_ is fed by the imu thread, read once more by stop()
  SysidEstimator core_;
  bool stopped_{false};
  bool have_first_{false};
  std::uint64_t first_ns_{0}, next_report_ns_{0};
  std::mutex pair_mutex_;  // the latest-speeds slot between the two reader threads
  SamplePairer pairer_;
  std::atomic<std::uint64_t> imu_{0}, paired_{0}, bad_speeds_{0};
  std::atomic<bool> write_failed_{false};
  dds::Reader<msg::RotorSpeeds> speeds_reader_;  // readers last: destroyed first
  dds::Reader<msg::ImuSample> imu_reader_;
};
}  // namespace

std::unique_ptr<runtime::Component> make_sysid_node(const runtime::ComponentContext& context,
                                                    const SysidNodeConfig& config) {
  return std::make_unique<SysidNode>(context, config);
}
}  // namespace mavstack::sysid
