#pragma once
/// @file simulator.h
/// The one loop that owns time (style rule 1). It integrates the closed-loop state (plant plus
/// controller state) as one vector with Boost.Odeint, steps exactly onto every discontinuity
/// (fault window edges, bump edges), samples the output at a fixed period and reports numerical
/// failure as a status with its time, keeping the partial trajectory.

#include <string>
#include <vector>

#include "suspsim/actuation.h"
#include "suspsim/actuator_fault.h"
#include "suspsim/controller_config.h"
#include "suspsim/half_car.h"
#include "suspsim/road.h"
#include "suspsim/trajectory.h"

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
  /// controller runs at t = k * control_period_s and its command and its state derivative are
  /// held until the next instant (its state is then integrated by forward Euler per period).
  double control_period_s{0.0};
  bool operator==(const SimulationConfig&) const = default;
};

/// Throws std::invalid_argument naming the field, value and allowed range.
void Validate(const SimulationConfig& config);

/// What the controller acts on: the TRUE plant, its road and its faults.
struct Plant {
  HalfCarParams truth;
  MomentArms arms{MomentArms::kConstant};
  RoadProfile road;
  FaultSchedule faults;
  ActuatorConfig actuators;  ///< ideal by default
  SensorConfig sensors;      ///< perfect by default
};

enum class Termination {
  kReachedEnd,
  kNonFinite,         ///< NaN or Inf in the state or its derivative
  kStepSizeCollapse,  ///< the adaptive step fell below min_step_s or could not be adjusted
  kWallTimeBudget,    ///< the wall-clock budget ran out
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

struct SimulationResult {
  Trajectory trajectory;
  SimulationStatus status;
};

/// Validates the plant (parameters, faults, actuators, sensors) against the configuration:
/// sensor noise and delay need sampled-data control, the delay a multiple of its period.
void Validate(const Plant& plant, const SimulationConfig& config);

/// Simulates `controller` (built from nominal parameters) on the true `plant` from x0.
/// The passive controller has no actuator: no fault is applied to it.
SimulationResult Simulate(const Plant& plant, const AnyController& controller,
                          const SimulationConfig& config, const HalfCarState& x0);

}  // namespace suspsim
