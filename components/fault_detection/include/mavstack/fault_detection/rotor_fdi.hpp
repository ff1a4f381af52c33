#pragma once
// Rotor fault detection and isolation (FDI), the pure core (issue #20): which rotor has failed, and
// how. Inputs are stamped samples of three topics; time comes only from their stamps.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "mavstack/allocation/allocator.hpp"
#include "mavstack/common/sample_gate.hpp"
#include "mavstack/vehicle/vehicle_description.hpp"

namespace mavstack::fault_detection {

using allocation::kMaxRotors;
using allocation::RotorVector;

/// How a rotor failed.
enum class FaultKind {
  kMotorStopped,  // the measured speed fell far below what the command and the motor lag predict
  kThrustLost,    // the motor spins, but the vehicle's motion lacks that rotor's thrust (propeller)
};

/// Rotor speeds: commanded (RotorCommand) or measured by the ESCs (RotorSpeeds).
struct RotorSpeedsSample {
  std::uint64_t stamp_ns;
  RotorVector speed_rad_s;  // n, one entry per rotor (rad/s)
  std::uint64_t seq{0};     // header.seq; 0: not numbered
};

/// One IMU sample (at the centre of mass, axes along B).
struct ImuSample {
  std::uint64_t stamp_ns;
  Eigen::Vector3d w_B;  // gyro (rad/s)
  Eigen::Vector3d f_B;  // specific force (m/s^2); z_B carries T of Eq. 18
  std::uint64_t seq{0};  // header.seq; 0: not numbered
};

/// Tuning, with defaults for a FireFly-class vehicle and an ADIS16448-class IMU at 1 kHz.
struct RotorFdiConfig {
  // Thrust-loss monitor (IMU against Eq. 18 from the measured speeds).
  double imu_period_s{0.001};         // nominal IMU period: designs the filter (s), > 0
  double filter_cutoff_hz{30.0};      // 2nd-order Butterworth on measured and predicted u_i (Hz),
                                      // in (0, 0.4 / imu_period_s)
  double loss_threshold{0.5};         // phi (fraction of a rotor's thrust missing) to declare, in (0, 1]
  double loss_persistence_s{0.025};   // phi above threshold on the same rotor this long (s), >= 0
  double min_signature_sigma{10.0};   // judge rotor i only while its full loss would move the
                                      // residual by this many standard deviations (weighted norm
                                      // of s_i): an idling rotor's propeller cannot be seen, > 0
  double min_explained{0.5};          // the best rotor must explain this share of the weighted
                                      // residual energy, in [0, 1)
  double gyro_noise_density{1.1519e-4};   // rad/s/sqrt(Hz), > 0: weights of the rate axes
  double accel_noise_density{2.2556e-3};  // m/s^2/sqrt(Hz), > 0: weight of the thrust axis
  double model_error_fraction{0.05};  // model error per axis as a fraction of one rotor's hover
                                      // effect on that axis (k, A, drag, quantization), >= 0
  double bias_time_constant_s{0.0};   // > 0: subtract a residual offset proportional to T (a
                                      // centre-of-mass offset, k errors), tracked with this time
                                      // constant while no phi exceeds half the threshold, and
                                      // unconditionally over the first settle time (the vehicle is
                                      // assumed healthy when the FDI starts) (s); 0: off. Feed it
                                      // flight only: ground contact would be learnt
  double min_thrust_fraction{0.5};    // judge only while the predicted T is at least this fraction
                                      // of the hover thrust (not at idle or on the ground), [0, 1)
  double settle_time_s{0.1};          // after the first sample or a gap: no decisions (s), >= 0
  double max_imu_gap_s{0.005};        // a larger step between IMU stamps restarts the filters (s)
  double speeds_timeout_s{0.02};      // measured speeds older than this: the monitor pauses (s)
  // Motor-stop monitor (measured speeds against the lagged command).
  double stop_threshold{0.5};         // speed deficit (n_expected - n_meas) / n_expected, in (0, 1)
  double stop_persistence_s{0.03};    // deficit above threshold this long (s), >= 0
  double stop_min_expected_rad_s{50.0};  // rotors expected slower than this are not judged (rad/s)
  double command_timeout_s{0.1};      // an older command is not used (s), > 0
};

/// One declared failure.
struct Detection {
  int rotor_index;        // from 0
  FaultKind kind;
  std::uint64_t stamp_ns;  // stamp of the sample that completed the persistence
  double fraction;        // kThrustLost: estimated phi; kMotorStopped: speed deficit (both 0..1)
};

/// Bad or unusable input: ignored, counted here, never thrown. Each stream passes a SampleGate
/// (non-finite, wrong rotor count as bad_size, duplicate, reordered, far-future stamps; a new
/// timeline restarts the filters and monitors but keeps the latched failures).
struct RotorFdiCounters {
  SampleGateCounters imu, speeds, command;
  std::uint64_t imu_gaps{0};      // IMU restarts after a gap longer than max_imu_gap_s
  std::uint64_t stale_speeds{0};  // IMU samples without fresh measured speeds
};

/// The largest test statistics seen after settling while no rotor was declared failed: the
/// detection margin of a flight is threshold / statistic.
struct NominalStatistics {
  double max_loss_fraction{0.0};      // largest phi_i of any rotor
  std::uint64_t max_loss_stamp_ns{0};
  int max_loss_rotor{-1};
  double max_speed_deficit{0.0};      // largest speed deficit of any judged rotor
  std::uint64_t max_deficit_stamp_ns{0};
  int max_deficit_rotor{-1};
};

/// The latest values of the thrust-loss monitor, for status messages and tests.
struct LossMonitorState {
  Eigen::Vector4d residual{Eigen::Vector4d::Zero()};  // r - bias, filtered (u_i units)
  Eigen::Vector4d bias{Eigen::Vector4d::Zero()};  // subtracted model error (bias_time_constant_s)
  RotorVector phi;                    // WLS fit per rotor (0 for failed and unobservable rotors)
  RotorVector signature_sigma;        // weighted norm of each rotor's loss signature s_i
  int best_rotor{-1};                 // the rotor whose loss explains r best (-1: none)
  double explained{0.0};              // its share of the weighted residual energy
};

/// Rotor FDI. Two monitors, each isolating the rotor index:
///  - motor stopped: the expected speed follows the command through the motor's first-order lag
///    (tau_up / tau_down of the vehicle file, solved exactly between stamps), so a command step is
///    no fault; a rotor whose measured speed stays below (1 - stop_threshold) of its expected
///    speed for stop_persistence_s has stopped.
///  - thrust lost: r = u_measured - u_predicted, u_i = [dw/dt, T] of Eq. 18. u_measured is the
///    gyro's backward difference and the specific force along z_B; u_predicted is diag(k) A n^2
///    from the measured speeds of the rotors not yet failed, plus Euler's gyroscopic term
///    -I^-1 (w x I w). Both pass the same low-pass filter (the prediction per rotor, so that a
///    declared rotor leaves it without a transient). Losing a fraction phi_i of rotor i's thrust
///    changes u_i by -phi_i diag(k) A_i n_i^2 (its filtered column is the signature s_i); phi_i is
///    fitted by least squares weighted by each axis's noise plus model error, the rotor with the
///    largest explained energy is the candidate, and it is declared when phi_i > loss_threshold
///    holds (and the fit explains min_explained of the residual) for loss_persistence_s. Rotors
///    whose signature is too small to tell from noise (near idle) are not judged; so a stopping
///    motor, whose signature vanishes with its speed, is left to the first monitor.
/// Each sample is judged with the latest accepted samples of the
/// other streams (speeds older than speeds_timeout_s pause the thrust monitor). Failures latch
/// until reset() (call it at take-off if bias tracking is on). No sample allocates memory.
class RotorFdi {
 public:
  /// A, k and the rotor limits from `allocator`; motor time constants, inertia (for the
  /// gyroscopic term; a lumped vehicle has none and the term is left out) from `vehicle`.
  /// @throws std::invalid_argument if a config value is out of its documented range.
  RotorFdi(const allocation::Allocator& allocator, const vehicle::VehicleDescription& vehicle,
           const RotorFdiConfig& config = RotorFdiConfig());

  /// Each returns true if the sample declared a new failure. Never throws.
  bool on_rotor_command(const RotorSpeedsSample& command);
  bool on_rotor_speeds(const RotorSpeedsSample& measured);
  bool on_imu(const ImuSample& imu);

  /// Forgets every failure, detection and statistic and restarts the filters; counters stay.
  void reset();

  int rotor_count() const { return rotor_count_; }
  const std::vector<bool>& failed_rotors() const { return failed_; }
  const std::vector<Detection>& detections() const { return detections_; }
  RotorFdiCounters counters() const;  // a snapshot
  const NominalStatistics& nominal() const { return nominal_; }
  const LossMonitorState& loss_monitor() const { return loss_; }
  const RotorVector& speed_deficit() const { return deficit_; }
  /// Standard deviation per axis of the filtered residual used as WLS weight (u_i units).
  const Eigen::Vector4d& residual_sigma() const { return sigma_; }

 private:
  // 2nd-order Butterworth (bilinear, prewarped), transposed direct form II, one coefficient set
  // for every channel: channels 0-2 dw/dt, 3 f_z, 4-6 gyroscopic term, 7.. n_i^2.
  static constexpr int kChannels = 7 + kMaxRotors;
  using Channels = Eigen::Array<double, kChannels, 1>;
  struct Filter {
    double b0, b1, b2, a1, a2;
    Channels z1, z2;
    void reset_to(const Channels& x);
    Channels step(const Channels& x);
  };

  bool admit(SampleGate* gate, const RotorSpeedsSample& s);
  void restart_monitors();
  void advance_expected(std::uint64_t stamp_ns);
  bool declare(int rotor, FaultKind kind, std::uint64_t stamp_ns, double fraction);
  void restart_filters();

  RotorFdiConfig config_;
  int rotor_count_;
  Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, kMaxRotors> ka_;  // diag(k) A (Eq. 18)
  double speed_max_;
  double hover_thrust_;
  double tau_up_, tau_down_;
  Eigen::Vector3d gyroscopic_;  // (Iyy-Izz)/Ixx, (Izz-Ixx)/Iyy, (Ixx-Iyy)/Izz; 0 if unknown
  Eigen::Vector4d sigma_;
  Eigen::Vector4d weight_;      // 1 / sigma^2

  Filter filter_;
  std::vector<bool> failed_;
  std::vector<Detection> detections_;  // capacity rotor_count: at most one per rotor
  SampleGate imu_gate_, speeds_gate_, command_gate_;
  RotorFdiCounters counters_;  // imu_gaps, stale_speeds; the gates count the rest
  NominalStatistics nominal_;
  LossMonitorState loss_;

  // Commands and the motor model.
  bool have_command_{false};
  std::uint64_t command_stamp_ns_{0};
  RotorVector command_;
  bool have_expected_{false};
  std::uint64_t expected_stamp_ns_{0};
  RotorVector expected_;

  // Measured speeds and the motor-stop monitor.
  bool have_speeds_{false};
  std::uint64_t speeds_stamp_ns_{0};
  RotorVector speeds_squared_;
  RotorVector deficit_;
  std::array<std::uint64_t, kMaxRotors> deficit_since_ns_{};
  std::array<bool, kMaxRotors> deficit_active_{};

  // IMU and the thrust-loss monitor.
  bool have_imu_{false};
  bool restart_{true};  // the next usable IMU sample re-initializes the filters
  std::uint64_t imu_stamp_ns_{0};
  std::uint64_t settle_until_ns_{0};
  Eigen::Vector3d w_prev_B_{Eigen::Vector3d::Zero()};
  double f_z_prev_{0.0};
  RotorVector n2_prev_;
  Eigen::Vector4d bias_per_thrust_{Eigen::Vector4d::Zero()};
  bool bias_started_{false};
  std::uint64_t bias_start_ns_{0};
  int candidate_{-1};
  std::uint64_t candidate_since_ns_{0};
};

}  // namespace mavstack::fault_detection
