#pragma once
/// @file actuation.h
/// Realistic actuators and sensors, all off by default (and in the `paper` scenario):
/// force saturation and a first-order lag with a rate limit per physical actuator, and sensor
/// noise and delay on the measured state. Sampled-data control (zero-order hold) is
/// SimulationConfig::control_period_s.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <span>
#include <vector>

#include "suspsim/base/units.h"
#include "suspsim/sensing/vehicle_sensors.h"
#include "suspsim/vehicle/half_car.h"

namespace suspsim {

/// One model for both physical actuators (front and rear): ideal, a first-order lag
/// (bandwidth_Hz) or a second-order servo (natural_frequency_Hz, damping_ratio), never both.
struct ActuatorConfig {
  double bandwidth_Hz{0.0};      ///< first-order lag corner; 0: no first-order lag
  double max_force_N{0.0};       ///< |F| saturation of the command; 0: unlimited
  double max_rate_N_per_s{0.0};  ///< |dF/dt| of the lag or servo; 0: unlimited (needs either)
  /// Second-order servo F'' = w^2 (u - F) - 2 zeta w F', w = 2 pi natural_frequency_Hz;
  /// 0: no servo.
  double natural_frequency_Hz{0.0};
  double damping_ratio{0.7};  ///< zeta of the servo, > 0
  bool operator==(const ActuatorConfig&) const = default;
  bool has_lag() const noexcept { return bandwidth_Hz > 0.0; }
  bool has_servo() const noexcept { return natural_frequency_Hz > 0.0; }
  bool has_dynamics() const noexcept { return has_lag() || has_servo(); }
};
/// Throws std::invalid_argument naming the field, value and allowed range.
void Validate(const ActuatorConfig& actuators);

/// Saturates a command: clamp to +/- max_force_N when a limit is set.
[[gnu::always_inline]] inline double SaturateForce(const ActuatorConfig& a,
                                                   double command_N) noexcept {
  if (a.max_force_N <= 0.0) return command_N;
  return std::clamp(command_N, -a.max_force_N, a.max_force_N);
}

/// Lag state derivative: (command - force) 2 pi bandwidth, clamped to +/- max_rate_N_per_s.
[[gnu::always_inline]] inline double ActuatorForceRate(const ActuatorConfig& a, double command_N,
                                                       double force_N) noexcept {
  const double rate = (command_N - force_N) * 2.0 * kPi * a.bandwidth_Hz;
  if (a.max_rate_N_per_s <= 0.0) return rate;
  return std::clamp(rate, -a.max_rate_N_per_s, a.max_rate_N_per_s);
}

/// The lag's force while its command is held: the exact solution of
/// dF/dt = ActuatorForceRate(a, command_N, F) from F(0) = force_N. While the lag would move
/// faster than max_rate_N_per_s, F ramps at that rate; once |command - F| 2 pi bandwidth is
/// within it, F approaches the command as e^(-2 pi bandwidth t). Sampled-data control holds the
/// command over each segment, so the loop uses this instead of integrating the lag: the lag is
/// exact, and the integrator's error control need not resolve its exponential.
class HeldLag {
 public:
  HeldLag() = default;
  /// Needs a.has_lag().
  HeldLag(const ActuatorConfig& a, double command_N, double force_N) noexcept;
  /// When the rate limit lets go (F' jumps from the ramp's rate to the exponential's
  /// curvature): infinity when it never acts.
  double RampEnd() const noexcept {
    return ramp_s_ > 0.0 ? ramp_s_ : std::numeric_limits<double>::infinity();
  }
  /// F at tau_s >= 0 seconds after the hold began (force_N itself at 0).
  [[gnu::always_inline]] inline double ForceAt(double tau_s) const noexcept {
    if (tau_s <= 0.0) return force_N_;
    if (tau_s < ramp_s_) return force_N_ + ramp_rate_N_per_s_ * tau_s;
    return command_N_ - error_after_ramp_N_ * std::exp(-w_ * (tau_s - ramp_s_));
  }

 private:
  double command_N_{0.0};
  double force_N_{0.0};
  double w_{0.0};                   ///< 2 pi bandwidth, rad/s
  double ramp_s_{0.0};              ///< how long the rate limit acts (0: not at all)
  double ramp_rate_N_per_s_{0.0};   ///< +-max_rate_N_per_s while it does
  double error_after_ramp_N_{0.0};  ///< command - F when the exponential begins
};

/// The servo's force and force-rate derivatives at (force, rate) for a command: F' is the rate,
/// clamped to +/- max_rate_N_per_s, and a rate state beyond the limit is pulled back to it at
/// 10 w (back-calculation), so that it does not wind up.
struct ServoDerivatives {
  double force_N_per_s;
  double rate_N_per_s2;
};
ServoDerivatives ServoDerivativesAt(const ActuatorConfig& a, double command_N, double force_N,
                                    double rate_N_per_s) noexcept;

/// Noise and delay on what the controller measures. Both need sampled-data control.
struct SensorConfig {
  HalfCarState
      noise_std{};  ///< standard deviation per state, in the state's unit (m, m/s, rad, rad/s)
  std::uint64_t seed{1};
  double delay_s{0.0};  ///< a multiple of the control period
  /// The quantum of each reading, in the state's unit (an ADC's or an encoder's resolution):
  /// the reading is rounded to the nearest multiple, after the noise. 0: not quantised.
  HalfCarState resolution{};
  /// What the controller is given: the state (with the noise, delay and resolution above), or
  /// the Kalman estimate from the production sensors of `vehicle` (which then have their own
  /// noise, bias and resolution, and the same delay).
  Feedback feedback{Feedback::kState};
  VehicleSensorConfig vehicle;
  bool operator==(const SensorConfig&) const = default;
  bool has_noise() const noexcept;
  bool has_quantisation() const noexcept;
};

/// x rounded to the nearest multiple of `quantum` (halves away from zero); x itself when
/// quantum is 0.
[[gnu::always_inline]] inline double Quantise(double x, double quantum) noexcept {
  return quantum > 0.0 ? quantum * std::round(x / quantum) : x;
}
void Validate(const SensorConfig& sensors);

/// Seeded Gaussian noise, the same sequence with every standard library: mt19937_64 (fully
/// specified by the standard) and Boost.Random's ziggurat normal distribution (fixed by Boost,
/// where std::normal_distribution's algorithm is left to the implementation).
class SensorNoise {
 public:
  explicit SensorNoise(const SensorConfig& sensors);
  /// Noise of standard deviation std_dev[i] on channel i (the span is copied).
  SensorNoise(std::span<const double> std_dev, std::uint64_t seed);
  /// Adds one draw per channel with a positive std (std_dev[i] * N(0, 1)) to x.
  void Corrupt(std::span<double> x) noexcept;

 private:
  double StandardNormal() noexcept;
  std::vector<double> std_;
  std::mt19937_64 engine_;
};

}  // namespace suspsim
