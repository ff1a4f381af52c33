// Real-time factor of the plant core alone: 1 ms steps (4 RK4 substeps) with every sensor at its
// default rate and noise, mean wind plus Dryden gusts, one core. The counter "rtf" is simulated
// seconds per wall-clock second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "mavstack/common/paths.hpp"
#include "mavstack/sim/plant.hpp"
#include "mavstack/vehicle/vehicle_description.hpp"

namespace mavstack::sim {
namespace {

constexpr std::uint64_t kStepNs = 1000000;  // 1 ms
constexpr int kResetSteps = 10000;          // back to the start every 10 s of simulated time

PlantModel firefly() {
  const vehicle::VehicleDescription d = vehicle::load_vehicle_file(
      paths::data_file("vehicles/firefly.yaml"));
  std::vector<vehicle::RotorDescription> rotors;
  for (int i = 0; i < 6; ++i) {  // hexa_x, spins +1 -1 ... (see RotorSpec)
    const double angle = (30.0 + 60.0 * i) * EIGEN_PI / 180.0;
    rotors.push_back(
        {Eigen::Vector3d(d.arm_length_m * std::cos(angle), d.arm_length_m * std::sin(angle), 0.0),
         i % 2 == 0 ? 1 : -1, std::nullopt});
  }
  return make_plant_model(d, rotors);
}

void run(benchmark::State& bench, SimConfig config, bool airborne) {
  const PlantModel model = firefly();
  const double n_h =
      std::sqrt(model.mass_kg * model.gravity_m_s2 / (6.0 * model.rotors[0].force_constant));
  config.wind.mean_W = Eigen::Vector3d(2.0, 0.0, 0.0);
  config.wind.gusts.enabled = true;
  Plant plant(model, config);
  PlantState start = plant.state();
  if (airborne) {
    start.body.p_W.z() = 100.0;
    start.rotor_speed_rad_s = RotorVector::Constant(6, n_h);
    start.landed = false;
  }
  plant.set_state(start);
  RotorCommand command;
  command.armed = true;
  command.speed_rad_s = RotorVector::Constant(6, airborne ? n_h : 0.5 * n_h);
  StepOutputs outputs;
  std::int64_t steps = 0;
  for (auto _ : bench) {
    command.speed_rad_s[0] = n_h * (1.0 + 1e-3 * static_cast<double>(steps % 7));  // a live input
    plant.step(kStepNs, command, &outputs);
    benchmark::DoNotOptimize(outputs.imu.data());
    if (++steps % kResetSteps == 0) {
      plant.set_state(start);
    }
  }
  bench.SetItemsProcessed(steps);
  bench.counters["rtf"] =
      benchmark::Counter(static_cast<double>(steps) * 1e-3, benchmark::Counter::kIsRate);
}

// The default plant (deploy/sim/default.yaml) flying in wind and gusts.
void BM_PlantStepDefault(benchmark::State& bench) { run(bench, SimConfig{}, true); }
BENCHMARK(BM_PlantStepDefault);

// Same with 8 substeps (125 us): the cost of a finer grid.
void BM_PlantStep8Substeps(benchmark::State& bench) {
  SimConfig config;
  config.substeps = 8;
  run(bench, config, true);
}
BENCHMARK(BM_PlantStep8Substeps);

// Landed, held by the ground: sensors and motors only, no RK4.
void BM_PlantStepLanded(benchmark::State& bench) { run(bench, SimConfig{}, false); }
BENCHMARK(BM_PlantStepLanded);

}  // namespace
}  // namespace mavstack::sim

BENCHMARK_MAIN();
