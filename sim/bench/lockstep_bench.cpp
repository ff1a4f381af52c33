// Real-time factor of a lockstep loop over DDS between two processes: this process answers every IMU
// sample with a hover rotor command (the cheapest possible stack), a `mav run` child hosts the plant.
//   lockstep_bench [--seconds S] [--domain D]      simulated seconds (default 10)
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "mavstack/common/clock.hpp"
#include "mavstack/common/paths.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/msg/control.h"
#include "mavstack/msg/sensors.h"

int main(int argc, char** argv) {
  using namespace mavstack;
  double seconds = 10.0;
  int domain = 160;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--seconds") == 0) seconds = std::atof(argv[i + 1]);
    if (std::strcmp(argv[i], "--domain") == 0) domain = std::atoi(argv[i + 1]);
  }
  const std::string process_file = paths::data_file("processes/plant_lockstep.yaml");
  dds::ParticipantOptions o;
  o.domain_id = domain;
  o.name = "lockstep_bench";
  dds::Participant p(o);
  dds::Writer<msg::RotorCommand> commands(p, "rotor_command");
  const double n_hover = std::sqrt(1.5 * 9.81 / (6.0 * 8.54858e-06));  // FireFly
  std::atomic<std::uint64_t> last_stamp{0}, count{0}, first_wall{0}, last_wall{0};
  dds::Reader<msg::ImuSample> imu(p, "imu", [&](const msg::ImuSample& s, const dds::SampleInfo&) {
    msg::RotorCommand c;
    c.header().stamp_ns(s.header().stamp_ns());
    c.rotor_count(6);
    for (int i = 0; i < 6; ++i) c.speed_rad_s()[static_cast<std::size_t>(i)] = n_hover;
    commands.publish(c);
    const std::uint64_t now = clock::now_ns();
    if (count++ == 0) first_wall = now;
    last_wall = now;
    last_stamp = s.header().stamp_ns();
  });
  const pid_t child = fork();
  if (child == 0) {
    const std::string d = std::to_string(domain);
    execl(MAVSTACK_MAV, "mav", "run", process_file.c_str(), "--domain", d.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const std::uint64_t deadline = clock::now_ns() + static_cast<std::uint64_t>((seconds * 5.0 + 30.0) * 1e9);
  while (static_cast<double>(last_stamp.load()) * 1e-9 < seconds && clock::now_ns() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(child, SIGTERM);
  int status = 0;
  waitpid(child, &status, 0);
  const double sim_s = static_cast<double>(last_stamp.load()) * 1e-9;
  const double wall_s = static_cast<double>(last_wall.load() - first_wall.load()) * 1e-9;
  std::printf("lockstep over DDS (2 processes): %.3f s simulated in %.3f s wall: real-time factor %.1f, "
              "%.1f us per step, %llu IMU samples answered\n",
              sim_s, wall_s, wall_s > 0 ? sim_s / wall_s : 0.0, wall_s > 0 ? wall_s / (sim_s * 1e3) * 1e6 : 0.0,
              static_cast<unsigned long long>(count.load()));
  return sim_s >= seconds * 0.99 ? 0 : 1;
}
