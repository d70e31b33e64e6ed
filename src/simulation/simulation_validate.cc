#include "suspsim/simulation/simulator.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <fmt/format.h>

#include "suspsim/base/validation_error.h"

namespace suspsim {
namespace {

// A run hands its samples to consumers and keeps none, so the number it logs is limited only
// for sanity: 1e10 samples is 116 days at the paper's 1 kHz.
constexpr double kMaxLoggedSamples = 1e10;
// A sample is about 450 bytes: 1e7 of them (2.8 h at 1 kHz) are 4.5 GB of trajectory, the most
// a run may keep in memory (Python, the figures of `suspsim paper`).
constexpr double kMaxKeptSamples = 1e7;

// The keys are the settings' own, under the owner "simulation" (their table in a scenario
// file), except the plant's cross-checks below, whose keys are already paths in a scenario.
ValidationError SettingError(std::string key, double value, std::string problem) {
  return ValidationError({.key = std::move(key),
                          .value = fmt::format("{}", value),
                          .problem = std::move(problem),
                          .owner = "simulation"});
}

void RequirePositive(double v, const char* field) {
  if (!std::isfinite(v) || v <= 0.0) throw SettingError(field, v, "must be finite and > 0");
}

}  // namespace

void ValidateKeptTrajectory(const SimulationConfig& c) {
  // a log period that is not > 0 is Validate's error, not this one's
  if (!(c.log_period_s > 0.0)) return;
  const double samples = c.duration_s / c.log_period_s;
  if (samples > kMaxKeptSamples) {
    throw SettingError(
        "log_period_s", c.log_period_s,
        fmt::format("{:.3g} samples over duration_s = {} kept in memory would take {:.3g} GB; "
                    "allowed: at most {:.0e} kept samples (a longer log period, a shorter run, or "
                    "a run that streams to files: `suspsim run --out`)",
                    samples, c.duration_s, samples * static_cast<double>(sizeof(Sample)) * 1e-9,
                    kMaxKeptSamples));
  }
}

void Validate(const SimulationConfig& c) {
  RequirePositive(c.duration_s, "duration_s");
  RequirePositive(c.fixed_step_s, "fixed_step_s");
  RequirePositive(c.relative_tolerance, "relative_tolerance");
  RequirePositive(c.absolute_tolerance, "absolute_tolerance");
  RequirePositive(c.max_step_s, "max_step_s");
  RequirePositive(c.min_step_s, "min_step_s");
  RequirePositive(c.log_period_s, "log_period_s");
  if (c.log_period_s > c.duration_s) {
    throw SettingError("log_period_s", c.log_period_s,
                       fmt::format("must not exceed duration_s = {}", c.duration_s));
  }
  if (c.duration_s / c.log_period_s > kMaxLoggedSamples) {
    throw SettingError("log_period_s", c.log_period_s,
                       fmt::format("{:.3g} samples over duration_s = {}; allowed: at most {:.0e} "
                                   "samples (a longer log period or a shorter run)",
                                   c.duration_s / c.log_period_s, c.duration_s, kMaxLoggedSamples));
  }
  if (!std::isfinite(c.wall_time_budget_s) || c.wall_time_budget_s < 0.0) {
    throw SettingError("wall_time_budget_s", c.wall_time_budget_s,
                       "must be finite and >= 0 (0: no budget)");
  }
  if (!std::isfinite(c.control_period_s) || c.control_period_s < 0.0 ||
      c.control_period_s > c.duration_s) {
    throw SettingError(
        "control_period_s", c.control_period_s,
        fmt::format("must be in [0, duration_s = {}] (0: continuous)", c.duration_s));
  }
  if (c.control_period_s > 0.0 && c.duration_s / c.control_period_s > 1e8) {
    throw SettingError("control_period_s", c.control_period_s, "more than 1e8 control instants");
  }
  // The outputs in flight are held in memory, one per period of delay.
  constexpr std::uint32_t kMaxDelayPeriods = 100000;
  if (c.computation_delay_periods > kMaxDelayPeriods) {
    throw SettingError("computation_delay_periods", c.computation_delay_periods,
                       fmt::format("allowed: 0 to {}", kMaxDelayPeriods));
  }
  if (c.computation_delay_periods > 0 && c.control_period_s <= 0.0) {
    throw SettingError("computation_delay_periods", c.computation_delay_periods,
                       "a delay of whole control periods needs sampled-data control; set "
                       "control_period_s > 0");
  }
}

void Validate(const Plant& plant, const SimulationConfig& config) {
  Validate(config);
  Validate(plant.truth);
  Validate(plant.physics);
  Validate(plant.faults);
  Validate(plant.actuators);
  Validate(plant.sensors);
  Validate(plant.estimator);
  const bool sampled = config.control_period_s > 0.0;
  if (!sampled && (plant.sensors.has_noise() || plant.sensors.delay_s > 0.0 ||
                   plant.sensors.has_quantisation())) {
    throw ValidationError("sensors", "",
                          "noise, delay and resolution act on sampled measurements; set "
                          "simulation.control_period_s > 0");
  }
  if (!sampled && plant.sensors.feedback == Feedback::kEstimated) {
    throw ValidationError("sensors.feedback", "estimated",
                          "the Kalman filter runs at the control instants; set "
                          "simulation.control_period_s > 0");
  }
  if (plant.sensors.feedback == Feedback::kEstimated && plant.sensors.delay_s > 0.0) {
    throw ValidationError("sensors.delay_s", fmt::format("{}", plant.sensors.delay_s),
                          "must be 0 with sensors.feedback = \"estimated\": the Kalman filter "
                          "takes its readings as current (a delayed filter is not built)");
  }
  if (sampled && plant.sensors.delay_s > 0.0) {
    const double steps = plant.sensors.delay_s / config.control_period_s;
    if (std::abs(steps - std::round(steps)) > 1e-6) {
      throw ValidationError("sensors.delay_s", fmt::format("{}", plant.sensors.delay_s),
                            fmt::format("must be a multiple of simulation.control_period_s = {}",
                                        config.control_period_s));
    }
  }
}

}  // namespace suspsim
