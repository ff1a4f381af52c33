#include "sysid_command.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <memory>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/allocation/geometry_registry.hpp"
#include "mavstack/common/paths.hpp"
#include "mavstack/msg/sensors.h"
#include "mavstack/msg/type_table.hpp"
#include "mavstack/recorder/mcap_writer.hpp"
#include "mavstack/sim/sim_config.hpp"
#include "mavstack/sysid/excitation.hpp"
#include "mavstack/sysid/identification.hpp"
#include "mavstack/sysid/sysid_config.hpp"
#include "mavstack/sysid/sysid_estimator.hpp"
#include "mavstack/vehicle/vehicle_description.hpp"
#include "cli_args.hpp"
#include "plant_conversions.hpp"
#include "recording_identification.hpp"

namespace mavstack::tools {
namespace {

const char* const kNames[4] = {"k_wx", "k_wy", "k_wz", "k_T"};

int usage(const std::string& problem) {
  std::fprintf(stderr,
               "mav sysid: %s\n"
               "usage: mav sysid --simulate VEHICLE.yaml [--scenario S.yaml] [--seconds S] [--seed N]\n"
               "                 [--csv FILE] [--output FILE]\n"
               "       mav sysid FILE.mcap --vehicle VEHICLE.yaml [--phase NAME] [--truth VEHICLE.yaml] [--csv FILE]\n"
               "                 [--output FILE]\n"
               "  --simulate  fly the excitation with this (physical-form) vehicle in the plant core\n"
               "  FILE.mcap   a recording with imu and rotor_speeds (mav record / mav fly --record); --vehicle\n"
               "              gives the geometry (A of Eq. 15) and the rotor speed unit\n"
               "  --phase     only the samples of this flight phase (mav fly --record), e.g. excitation\n"
               "  --truth     compare with the k implied by this physical-form vehicle (Eqs. 16-18)\n"
               "  --scenario  excitation scenario (default deploy/scenarios/excitation.yaml)\n"
               "  --seconds   flight length (default: the scenario's)\n"
               "  --seed      plant noise seed (default: the sim file's)\n"
               "  --csv       write t, k and sigma per trace point\n"
               "  --output    write the identified lumped vehicle file\n"
               "  --record-samples FILE.mcap  also write the simulated imu and rotor_speeds as a recording\n",
               problem.c_str());
  return kExitUsage;
}

void print_truth(std::FILE* out, const sysid::SysidResult& result, const sysid::SysidEstimator& estimator,
                 const Eigen::Vector4d& truth) {
  for (int i = 0; i < 4; ++i) {
    const sysid::Estimate& e = result.k[static_cast<std::size_t>(i)];
    std::fprintf(out, "%-4s truth %.5e (Eqs. 16-18): error %+.3f %% (%.1f sigma)\n", kNames[i], truth[i],
                100.0 * (e.value / truth[i] - 1.0), std::abs(e.value - truth[i]) / e.sigma);
  }
  std::fprintf(out, "k_T by plain averaging: ratio of means %+.3f %%, mean of ratios %+.3f %%\n",
              100.0 * (estimator.thrust_ratio_of_means() / truth[3] - 1.0),
              100.0 * (estimator.thrust_mean_of_ratios() / truth[3] - 1.0));
}

// The estimates' history for deploy/sysid/convergence.gp (the paper's Fig. 5); truth columns NaN if unknown.
bool write_trace_csv(const std::string& csv, const sysid::SysidEstimator& estimator, const Eigen::Vector4d& truth) {
  std::ofstream out(csv);
  out << "# t_s k_wx k_wy k_wz k_T sigma_wx sigma_wy sigma_wz sigma_T truth_wx truth_wy truth_wz truth_T\n";
  char line[400];
  for (const sysid::TracePoint& p : estimator.trace()) {
    std::snprintf(line, sizeof line, "%.3f %.8e %.8e %.8e %.8e %.4e %.4e %.4e %.4e %.8e %.8e %.8e %.8e\n", p.t_s,
                  p.k[0], p.k[1], p.k[2], p.k[3], p.sigma[0], p.sigma[1], p.sigma[2], p.sigma[3], truth[0], truth[1],
                  truth[2], truth[3]);
    out << line;
  }
  return static_cast<bool>(out);
}

}  // namespace

namespace {
// A vehicle file with a parameter that was not identified would not load (or would fly a guess).
bool all_estimated(const sysid::SysidResult& result, std::FILE* out) {
  bool ok = true;
  for (int i = 0; i < 4; ++i) {
    const auto& e = result.k[static_cast<std::size_t>(i)];
    if (!e.valid || !std::isfinite(e.value) || !(e.value > 0.0)) {
      std::fprintf(out, "identified vehicle not written: %s has no valid estimate\n", kNames[i]);
      ok = false;
    }
  }
  return ok;
}
}  // namespace

int identify_recording(const std::string& file, const RecordingOptions& o, std::FILE* out_text) {
  sysid::TimeWindow window;
  if (!o.phase.empty()) {
    const std::optional<sysid::TimeWindow> phase = sysid::find_flight_phase(file, o.phase);
    if (!phase) return usage(file + " has no flight phase named '" + o.phase + "'");
    window = *phase;
    std::fprintf(out_text, "phase '%s': %.3f .. %.3f s\n", o.phase.c_str(), static_cast<double>(window.from_ns) * 1e-9,
                static_cast<double>(window.to_ns) * 1e-9);
  }
  allocation::GeometryRegistry registry;
  allocation::register_builtin_geometries(registry);
  const allocation::AllocationSetup setup = allocation::load_allocation_file(o.vehicle_file, &registry);
  const sysid::RecordingIdentification r = sysid::identify_recording(file, setup, window);
  if (!r.damage_warning.empty()) std::fprintf(stderr, "mav sysid: %s\n", r.damage_warning.c_str());
  std::fprintf(out_text, "%s: %llu messages, %llu imu, %llu rotor_speeds, %llu undecodable\n", file.c_str(),
              static_cast<unsigned long long>(r.messages), static_cast<unsigned long long>(r.imu),
              static_cast<unsigned long long>(r.rotor_speeds), static_cast<unsigned long long>(r.undecodable));
  if (r.imu == 0 || r.rotor_speeds == 0) {
    std::fprintf(stderr, "mav sysid: %s has no imu or no rotor_speeds samples\n", file.c_str());
    return 1;
  }
  const sysid::SysidEstimator& estimator = r.identification.estimator();
  const sysid::SysidResult result = estimator.result();
  std::fputs(sysid::format_result(result).c_str(), out_text);
  Eigen::Vector4d truth = Eigen::Vector4d::Constant(std::numeric_limits<double>::quiet_NaN());
  if (!o.truth_file.empty()) {
    truth = vehicle::lumped_parameters(vehicle::load_vehicle_file(o.truth_file));
    print_truth(out_text, result, estimator, truth);
  }
  if (!o.csv.empty() && !write_trace_csv(o.csv, estimator, truth)) return usage("cannot write " + o.csv);
  if (!o.output.empty()) {
    if (!all_estimated(result, out_text)) return 1;
    std::ofstream out(o.output);
    out << sysid::lumped_vehicle_yaml(setup.vehicle, result, "mav sysid " + file);
    if (!out) return usage("cannot write " + o.output);
    std::fprintf(out_text, "identified vehicle written to %s\n", o.output.c_str());
  }
  return 0;
}

int run_sysid(const std::vector<std::string>& args) {
  std::string vehicle_file, scenario_file;  // default: the shipped excitation
  std::string seconds, seed, csv, output, record_samples;
  bool simulate = false;
  RecordingOptions o;
  std::vector<std::string> recording_only;  // options of the recording form, given
  const auto recording_option = [&](const std::string& name, std::string* value) {
    return [&recording_only, name, value](const std::vector<std::string>& v) {
      *value = v[0];
      recording_only.push_back(name);
    };
  };
  std::vector<std::string> positional;
  try {
    positional = ArgParser()
                     .option("--simulate", 1,
                             [&](const std::vector<std::string>& v) {
                               vehicle_file = v[0];
                               simulate = true;
                             })
                     .value("--scenario", &scenario_file)
                     .value("--seconds", &seconds)
                     .value("--seed", &seed)
                     .value("--csv", &csv)
                     .value("--output", &output)
                     .value("--record-samples", &record_samples)
                     .option("--vehicle", 1, recording_option("--vehicle", &o.vehicle_file))
                     .option("--phase", 1, recording_option("--phase", &o.phase))
                     .option("--truth", 1, recording_option("--truth", &o.truth_file))
                     .parse(args);
  } catch (const UsageError& e) {
    return usage(e.what());
  }
  if (!simulate) {
    o.output = output;
    o.csv = csv;
    if (positional.size() != 1 || o.vehicle_file.empty()) {
      return usage("expected --simulate VEHICLE.yaml, or FILE.mcap --vehicle VEHICLE.yaml");
    }
    return identify_recording(positional[0], o, stdout);
  }
  if (!positional.empty()) return usage("unexpected argument '" + positional[0] + "'");
  if (!recording_only.empty()) return usage("unexpected argument '" + recording_only[0] + "'");

  if (scenario_file.empty()) scenario_file = mavstack::paths::data_file("scenarios/excitation.yaml");
  sysid::ExcitationScenario scenario = sysid::load_excitation_file(scenario_file);
  scenario.vehicle_file = vehicle_file;
  if (!seconds.empty()) {
    const std::optional<double> s = parse_number(seconds);
    if (!s || !(*s > 0.0)) return usage("--seconds: expected a number > 0");
    scenario.duration_s = *s;
  }
  sim::SimConfig config = scenario.sim_file.empty() ? sim::SimConfig{} : sim::load_sim_file(scenario.sim_file);
  if (!seed.empty()) {
    char* end = nullptr;
    config.seed = std::strtoull(seed.c_str(), &end, 10);
    if (*end != '\0') return usage("--seed: expected an integer");
  }
  allocation::GeometryRegistry registry;
  allocation::register_builtin_geometries(registry);
  const allocation::AllocationSetup setup = allocation::load_allocation_file(vehicle_file, &registry);
  if (setup.vehicle.lumped_k) return usage(vehicle_file + ": --simulate needs the physical form (mass, inertia, k_n)");
  const Eigen::Vector4d truth = vehicle::lumped_parameters(setup.vehicle);

  sysid::OfflineIdentification identification(setup);
  // Optionally the same samples as a recording, in the stack's message types (the offline path's input).
  std::unique_ptr<recorder::McapWriter> writer;
  std::uint16_t imu_channel = 0, speeds_channel = 0;
  if (!record_samples.empty()) {
    writer = std::make_unique<recorder::McapWriter>(record_samples);
    const std::uint16_t schema = writer->add_schema("mavstack::msg::ImuSample", "omgidl", msg::self_contained_idl("sensors"));
    const std::uint16_t schema2 = writer->add_schema("mavstack::msg::RotorSpeeds", "omgidl", msg::self_contained_idl("sensors"));
    imu_channel = writer->add_channel(schema, "mavstack/imu", "cdr", {});
    speeds_channel = writer->add_channel(schema2, "mavstack/rotor_speeds", "cdr", {});
  }
  const auto record = [&](std::uint16_t channel, std::uint64_t stamp, const std::vector<std::uint8_t>& bytes) {
    writer->write_message(channel, stamp, stamp, bytes.data(), bytes.size());
  };
  const sysid::ExcitationStats stats =
      sysid::fly_excitation(sysid::plant_model(setup.vehicle, *setup.geometry), config, scenario,
                            [&](const sim::StepOutputs& out) {
                              for (const auto& m : out.rotor_speeds) {
                                identification.add_rotor_speeds(m.stamp_ns, m.speed_rad_s);
                                if (writer) {
                                  const msg::RotorSpeeds rs = sim::to_msg(m, setup.vehicle.rotor_speed_unit_rad_s);
                                  record(speeds_channel, m.stamp_ns, msg::serialize_cdr(msg::type_entry<msg::RotorSpeeds>(), &rs));
                                }
                              }
                              for (const auto& imu : out.imu) {
                                identification.add_imu(imu.stamp_ns, imu.w_B, imu.f_B);
                                if (writer) {
                                  const msg::ImuSample is = sim::to_msg(imu);
                                  record(imu_channel, imu.stamp_ns, msg::serialize_cdr(msg::type_entry<msg::ImuSample>(), &is));
                                }
                              }
                            });
  if (writer) writer->close();
  const sysid::SysidEstimator& estimator = identification.estimator();
  const sysid::SysidResult result = estimator.result();
  std::printf("excitation: %.1f s, max |w| [%.2f %.2f %.2f] rad/s, max position error %.2f m, rotors %.0f..%.0f rad/s\n",
              scenario.duration_s, stats.max_rate_B.x(), stats.max_rate_B.y(), stats.max_rate_B.z(),
              stats.max_position_error_m, stats.min_rotor_speed_rad_s, stats.max_rotor_speed_rad_s);
  std::printf("%s", sysid::format_result(result).c_str());
  print_truth(stdout, result, estimator, truth);
  if (!csv.empty() && !write_trace_csv(csv, estimator, truth)) return usage("cannot write " + csv);
  if (!output.empty()) {
    if (!all_estimated(result, stdout)) return 1;
    std::ofstream out(output);
    out << sysid::lumped_vehicle_yaml(setup.vehicle, result, "mav sysid --simulate " + vehicle_file);
    if (!out) return usage("cannot write " + output);
    std::printf("identified vehicle written to %s\n", output.c_str());
  }
  return 0;
}

}  // namespace mavstack::tools
