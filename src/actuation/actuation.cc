#include "suspsim/actuation/actuation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <boost/random/normal_distribution.hpp>

#include "suspsim/base/units.h"
#include "suspsim/base/validation_error.h"

namespace suspsim {
namespace {

// Keys under the owner "actuators" or "sensors": their tables in a scenario file.
void RequireNonNegative(double v, const char* owner, std::string key) {
  if (!std::isfinite(v) || v < 0.0) {
    throw ValidationError({.key = std::move(key),
                           .value = fmt::format("{}", v),
                           .problem = "must be finite and >= 0 (0: off)",
                           .owner = owner});
  }
}

}  // namespace

void Validate(const ActuatorConfig& a) {
  RequireNonNegative(a.bandwidth_Hz, "actuators", "bandwidth_Hz");
  RequireNonNegative(a.max_force_N, "actuators", "max_force_N");
  RequireNonNegative(a.max_rate_N_per_s, "actuators", "max_rate_N_per_s");
  RequireNonNegative(a.natural_frequency_Hz, "actuators", "natural_frequency_Hz");
  if (!std::isfinite(a.damping_ratio) || a.damping_ratio <= 0.0) {
    throw ValidationError({.key = "damping_ratio",
                           .value = fmt::format("{}", a.damping_ratio),
                           .problem = "must be finite and > 0",
                           .owner = "actuators"});
  }
  if (a.has_lag() && a.has_servo()) {
    throw ValidationError({.key = "natural_frequency_Hz",
                           .value = fmt::format("{}", a.natural_frequency_Hz),
                           .problem = "a second-order servo and a first-order lag "
                                      "(actuators.bandwidth_Hz) exclude each other; set one to 0",
                           .owner = "actuators"});
  }
  if (a.max_rate_N_per_s > 0.0 && !a.has_dynamics()) {
    throw ValidationError({.key = "max_rate_N_per_s",
                           .value = fmt::format("{}", a.max_rate_N_per_s),
                           .problem =
                               "a rate limit acts on the actuator's dynamics; set "
                               "actuators.bandwidth_Hz or actuators.natural_frequency_Hz > 0",
                           .owner = "actuators"});
  }
}

HeldLag::HeldLag(const ActuatorConfig& a, double command_N, double force_N) noexcept
    : command_N_(command_N),
      force_N_(force_N),
      w_(2.0 * kPi * a.bandwidth_Hz),
      error_after_ramp_N_(command_N - force_N) {
  if (a.max_rate_N_per_s <= 0.0) return;
  const double rate = a.max_rate_N_per_s;
  const double free_error_N = rate / w_;  // below this error the rate limit does not act
  if (std::abs(error_after_ramp_N_) <= free_error_N) return;
  ramp_s_ = (std::abs(error_after_ramp_N_) - free_error_N) / rate;
  ramp_rate_N_per_s_ = std::copysign(rate, error_after_ramp_N_);
  error_after_ramp_N_ = std::copysign(free_error_N, error_after_ramp_N_);
}

ServoDerivatives ServoDerivativesAt(const ActuatorConfig& a, double command_N, double force_N,
                                    double rate_N_per_s) noexcept {
  const double w = 2.0 * kPi * a.natural_frequency_Hz;
  double rate_dot = w * w * (command_N - force_N) - 2.0 * a.damping_ratio * w * rate_N_per_s;
  double force_dot = rate_N_per_s;
  const double limit = a.max_rate_N_per_s;
  if (limit > 0.0) {
    force_dot = std::clamp(rate_N_per_s, -limit, limit);
    // Back-calculation against wind-up: beyond the limit the rate state is pulled back at
    // 10 w. A hard stop of the rate state would make the right-hand side discontinuous there
    // (the integrator chatters on the limit); this keeps it continuous.
    rate_dot -= 10.0 * w * (rate_N_per_s - force_dot);
  }
  return {force_dot, rate_dot};
}

bool SensorConfig::has_noise() const noexcept {
  return std::any_of(noise_std.begin(), noise_std.end(), [](double s) { return s > 0.0; });
}

bool SensorConfig::has_quantisation() const noexcept {
  return std::any_of(resolution.begin(), resolution.end(), [](double q) { return q > 0.0; });
}

void Validate(const SensorConfig& s) {
  for (std::size_t i = 0; i < s.noise_std.size(); ++i) {
    if (!std::isfinite(s.noise_std[i]) || s.noise_std[i] < 0.0) {
      // named by the state, as the scenario file and the trajectory's columns name it
      throw ValidationError({.key = fmt::format("noise_std.{}", kStateKeys[i]),
                             .value = fmt::format("{}", s.noise_std[i]),
                             .problem = "must be finite and >= 0",
                             .owner = "sensors"});
    }
  }
  for (std::size_t i = 0; i < s.resolution.size(); ++i) {
    RequireNonNegative(s.resolution[i], "sensors", fmt::format("resolution.{}", kStateKeys[i]));
  }
  RequireNonNegative(s.delay_s, "sensors", "delay_s");
  Validate(s.vehicle);
}

SensorNoise::SensorNoise(const SensorConfig& sensors)
    : SensorNoise(sensors.noise_std, sensors.seed) {}

SensorNoise::SensorNoise(std::span<const double> std_dev, std::uint64_t seed)
    : std_(std_dev.begin(), std_dev.end()), engine_(seed) {}

double SensorNoise::StandardNormal() noexcept {
  // Boost.Random's ziggurat: its algorithm is fixed by Boost (std::normal_distribution's is
  // left to each standard library), and it costs a third of Box-Muller's logarithm and sine
  return boost::random::normal_distribution<double>(0.0, 1.0)(engine_);
}

void SensorNoise::Corrupt(std::span<double> x) noexcept {
  for (std::size_t i = 0; i < x.size() && i < std_.size(); ++i) {
    if (std_[i] > 0.0) x[i] += std_[i] * StandardNormal();
  }
}

}  // namespace suspsim
