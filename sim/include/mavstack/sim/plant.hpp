#pragma once
// The plant simulator core: multicopter physics, sensors, wind and faults, stepped in simulated
// time only. No clock, threads or I/O: the node decides when to call step() (real time or
// lockstep) and publishes what it returns.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "mavstack/sim/dryden_gusts.hpp"
#include "mavstack/sim/plant_model.hpp"
#include "mavstack/sim/rigid_body.hpp"
#include "mavstack/sim/sim_config.hpp"

namespace mavstack::sim {

/// What the stack sends the motors.
struct RotorCommand {
  bool armed{false};        // false: motors stop (target 0, spinning down with the down lag)
  RotorVector speed_rad_s;  // one target per rotor, clamped to [n_min, n_max] while armed;
                            // a non-finite entry keeps that rotor's previous target (counted)
};

/// Full physical state. Rotor speeds are the actual (lagged) speeds.
struct PlantState {
  RigidBodyState body;
  RotorVector rotor_speed_rad_s;
  bool landed{false};  // held by the ground (see Plant)
};

struct ImuSample {
  std::uint64_t stamp_ns;
  Eigen::Vector3d w_B;  // gyro: w + bias + noise (rad/s), B
  Eigen::Vector3d f_B;  // accelerometer: specific force a - g + bias + noise (m/s^2), B;
                        // +g on z_B at rest on the ground, 0 in free fall
};

struct PoseMeasurement {
  std::uint64_t stamp_ns;      // time at which the pose was valid
  std::uint64_t delivered_ns;  // stamp_ns + latency (on the grid): when step() returns it
  Eigen::Vector3d p_W;         // (m)
  Eigen::Quaterniond q_WB;
};

/// Measured rotor speeds as the FireFly reports them (eq. 19).
struct RotorSpeedMeasurement {
  std::uint64_t stamp_ns;
  int rotor_count;
  int units[kMaxRotors];    // clamp(round(n / c_m), 1, 200)
  RotorVector speed_rad_s;  // units * c_m
};

struct GroundTruth {
  std::uint64_t stamp_ns;
  Eigen::Vector3d p_W, v_W;
  Eigen::Vector3d a_W;  // kinematic acceleration dv/dt (m/s^2); 0 while landed
  Eigen::Quaterniond q_WB;
  Eigen::Vector3d w_B;
  Eigen::Vector3d wind_W;  // mean + gust (m/s)
  RotorVector rotor_speed_rad_s;
  RotorVector thrust_fraction;                // 1 healthy, < 1 after a rotor-loss fault
  Eigen::Vector3d gyro_bias_B, accel_bias_B;  // the IMU's current biases
  bool landed;
  bool pose_dropout;
};

struct FaultEvent {
  enum class Kind { kRotorLoss, kMotorStop, kPoseDropoutBegin, kPoseDropoutEnd, kImuSpike };
  std::uint64_t stamp_ns;  // grid time at which it took effect
  Kind kind;
  int rotor_index;         // kRotorLoss, kMotorStop, else -1
  double thrust_fraction;  // kRotorLoss only
};

/// Everything one step() produced, in stamp order per kind. Reuse one instance: step() clears it
/// and keeps its capacity, so the 1 kHz loop does not allocate.
struct StepOutputs {
  std::vector<ImuSample> imu;
  std::vector<PoseMeasurement> pose;  // those delivered during the step (stamped earlier)
  std::vector<RotorSpeedMeasurement> rotor_speeds;
  std::vector<GroundTruth> ground_truth;
  std::vector<FaultEvent> faults;
  void clear();
};

/// Counters for the node's status topic.
struct PlantStatus {
  std::uint64_t substeps{0};
  std::uint64_t invalid_commands{0};  // commands with a non-finite entry
  std::uint64_t pose_dropped{0};      // pose samples suppressed by a dropout fault
  std::uint64_t imu_spikes{0};
  std::uint64_t pose_outliers{0};     // poses moved by the pose_outliers fault
  std::uint64_t takeoffs{0};
  std::uint64_t touchdowns{0};
};

/// Multicopter plant, integrated with RK4 on a fixed grid of substep_ns (config.step_s /
/// config.substeps; 250 us by default). Per substep:
///  - motors: first-order lag towards the clamped command, tau_up when speeding up and tau_down
///    when slowing down, solved exactly (n approaches its target monotonically, so the lag does
///    not switch inside a substep) and fed to the RK4 stages at t, t + h/2, t + h;
///  - forces: rotor thrust k_n n^2 along z_B, drag torque -spin k_m F about z_B, arm torques
///    r x F; body drag -D v_air_B and rotor drag -k_rd n_i (in-plane hub air velocity) per rotor,
///    with v_air = v - wind; gravity along -z_W. Rotor inertia and blade flapping are neglected.
///  - ground at z = 0 (for the centre of mass), a kinematic constraint: landed, the vehicle is held
///    at rest (v = w = 0; static friction holds it in place) until the thrust's vertical
///    component exceeds the weight. A substep that ends below z = 0 while descending is a
///    touchdown: z = 0, v = w = 0, roll and pitch levelled (the legs settle it), yaw kept. This
///    cannot bounce or blow up, at the cost of an instantaneous landing.
/// Wind is the mean plus Dryden gusts (DrydenGusts), updated once per base step. Sensors sample
/// the state at their grid times; every stamp is simulated time, 0 at start. Lockstep use: the
/// command passed to step() is held over (t, t + dt], so it answers the samples stamped t.
/// Determinism: each noise source has its own std::mt19937_64 derived from config.seed; the same
/// seed, model, config and step/command sequence give bit-identical outputs with the same build
/// (std::normal_distribution's algorithm is up to the standard library).
class Plant {
 public:
  /// @throws std::invalid_argument if the model is invalid (mass, inertia, rotor count or values,
  /// speed limits, time constants) or a fault names a rotor the model does not have.
  Plant(PlantModel model, const SimConfig& config);

  /// The samples due at t = 0 (IMU, pose if latency 0, rotor speeds, ground truth): what the
  /// stack answers with the first command. Call once, before the first step().
  void sample_initial(StepOutputs* outputs);

  /// Advances simulated time by dt_ns with `command` held: integrates every whole substep that
  /// fits (a remainder is carried to the next call, so real-time callers can pass measured
  /// elapsed time) and appends the samples due at grid times in (t, t + dt] to `outputs`
  /// (cleared first). Never throws; command size must equal rotor_count() (asserted).
  void step(std::uint64_t dt_ns, const RotorCommand& command, StepOutputs* outputs);

  std::uint64_t time_ns() const { return time_ns_; }  // last integrated grid time
  std::uint64_t substep_ns() const { return substep_ns_; }
  int rotor_count() const { return static_cast<int>(model_.rotors.size()); }
  const PlantModel& model() const { return model_; }
  const PlantState& state() const { return state_; }
  const PlantStatus& status() const { return status_; }
  /// Kinematic acceleration a_W at the current state (0 while landed).
  Eigen::Vector3d acceleration_W() const;

  /// Replaces the physical state (tests, resets). Rotor targets become the given speeds.
  void set_state(const PlantState& state);

 private:
  struct Wrench {
    Eigen::Vector3d force_B;   // all forces but gravity (N), B
    Eigen::Vector3d torque_B;  // (N m), B
  };
  struct ScheduledFault {
    std::uint64_t time_ns;
    FaultEvent::Kind kind;
    int rotor_index;
    double thrust_fraction;
  };
  struct ScheduledSpike {
    std::uint64_t time_ns;
    Eigen::Vector3d gyro_B, accel_B;
  };

  Wrench wrench(const RigidBodyState& x, const Eigen::Matrix3d& R_WB,
                const RotorVector& speed_rad_s) const;
  RigidBodyRate rate(const RigidBodyState& x, const RotorVector& speed_rad_s) const;
  void integrate_substep();
  void apply_due_faults(StepOutputs* outputs);
  void emit_due_samples(StepOutputs* outputs);
  ImuSample sample_imu(const Eigen::Vector3d& f_B, StepOutputs* outputs);
  void sample_pose();
  GroundTruth ground_truth(const Eigen::Vector3d& a_W) const;
  RotorSpeedMeasurement measure_rotor_speeds() const;

  PlantModel model_;
  Eigen::Matrix3d inertia_inverse_;
  Eigen::Vector3d body_drag_;
  double rotor_drag_;
  Eigen::Vector3d mean_wind_W_;
  bool gusts_enabled_;
  DrydenGusts gusts_;
  Eigen::Vector3d wind_W_;

  // Time grid (ns).
  std::uint64_t substep_ns_;
  std::uint64_t step_ns_;
  std::uint64_t imu_period_ns_, pose_period_ns_, rotor_speeds_period_ns_, ground_truth_period_ns_;
  std::uint64_t pose_latency_ns_;
  std::uint64_t time_ns_{0};
  std::uint64_t pending_ns_{0};
  double h_;  // substep (s)

  // Motors: exact first-order decay factors over h/2 and h.
  double decay_half_up_, decay_full_up_, decay_half_down_, decay_full_down_;
  RotorVector rotor_target_;
  RotorVector thrust_fraction_;
  std::array<bool, kMaxRotors> motor_stopped_{};  // motor_stop faults: commands ignored, target 0
  // Rotor table for wrench(): hub position (m), thrust_fraction * k_n, -spin * k_m.
  std::array<double, kMaxRotors> rotor_x_{}, rotor_y_{}, rotor_z_{}, thrust_gain_{}, yaw_gain_{};

  PlantState state_;
  PlantStatus status_;

  // Sensors.
  double gyro_sigma_, accel_sigma_;          // per-sample white noise std
  double gyro_bias_step_, accel_bias_step_;  // per-sample bias random-walk std
  Eigen::Vector3d gyro_bias_B_, accel_bias_B_;
  double position_sigma_, attitude_sigma_rad_;
  int pose_dropouts_active_{0};                 // overlapping dropouts nest
  std::deque<PoseMeasurement> pose_in_flight_;  // waiting out the latency
  std::mt19937_64 gyro_noise_rng_, gyro_bias_rng_, accel_noise_rng_, accel_bias_rng_;
  std::mt19937_64 pose_position_rng_, pose_attitude_rng_, pose_outlier_rng_;
  PoseOutlierFault pose_outliers_;
  std::normal_distribution<double> gyro_noise_, gyro_bias_, accel_noise_, accel_bias_;
  std::normal_distribution<double> pose_position_, pose_attitude_;

  // Faults, sorted by time; next_* index the first not yet applied.
  std::vector<ScheduledFault> faults_;
  std::size_t next_fault_{0};
  std::vector<ScheduledSpike> spikes_;
  std::size_t next_spike_{0};
};

}  // namespace mavstack::sim
