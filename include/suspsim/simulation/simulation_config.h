#pragma once
/// @file simulation_config.h
/// The settings of the loop that owns time (closed_loop.h) and how a run ends. Nothing here
/// knows a vehicle.

#include <cstdint>
#include <string>
#include <string_view>

namespace suspsim {

enum class IntegratorKind {
  kRungeKutta4,      ///< classical RK4 at a fixed step (odeint runge_kutta4)
  kDormandPrince45,  ///< Dormand-Prince 5(4), error control and dense output (odeint)
};

struct SimulationConfig {
  double duration_s{15.0};
  IntegratorKind integrator{IntegratorKind::kDormandPrince45};
  double fixed_step_s{1e-4};         ///< RK4 step (shortened to land on events)
  double relative_tolerance{1e-9};   ///< Dormand-Prince
  double absolute_tolerance{1e-12};  ///< Dormand-Prince
  double max_step_s{1e-3};           ///< Dormand-Prince
  double min_step_s{1e-12};          ///< an accepted step below this is a step-size collapse
  double log_period_s{1e-3};         ///< output sample period
  double wall_time_budget_s{0.0};    ///< 0: none; otherwise stop with kWallTimeBudget
  /// 0: continuous-time control. > 0: sampled-data control with a zero-order hold: the
  /// controller runs at t = k * control_period_s, its command is held until the next instant,
  /// and its own state follows its ODE on the held measurement (integrated with the plant).
  double control_period_s{0.0};
  /// The computation delay of sampled-data control, in whole control periods: the command
  /// computed at k T acts from (k + n) T (a zero command before n T). 0: acts at once.
  std::uint32_t computation_delay_periods{0};
  bool operator==(const SimulationConfig&) const = default;
};

/// Throws std::invalid_argument naming the field, value and allowed range.
void Validate(const SimulationConfig& config);

enum class Termination {
  kReachedEnd,
  kNonFinite,          ///< NaN or Inf in the state or its derivative
  kStepSizeCollapse,   ///< the adaptive step fell below min_step_s or could not be adjusted
  kWallTimeBudget,     ///< the wall-clock budget ran out
  kPhysicallyInvalid,  ///< the plant left what it models (a deflection or force beyond a limit)
  kControllerError,    ///< an outside law (plugin, Python) failed or returned a non-finite force
};
std::string_view TerminationName(Termination t) noexcept;

struct SimulationStatus {
  Termination reason{Termination::kReachedEnd};
  double t_s{0.0};      ///< where the run ended
  std::string message;  ///< human-readable cause
  long long steps{0};   ///< accepted integrator steps
  long long rhs_evaluations{0};
  bool ok() const noexcept { return reason == Termination::kReachedEnd; }
};

}  // namespace suspsim
