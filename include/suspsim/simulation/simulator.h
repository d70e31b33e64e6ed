#pragma once
/// @file simulator.h
/// The half car with the built-in controllers, simulated by the loop of closed_loop.h: the
/// blocks of half_car_blocks.h composed for any alternative of AnyController (visited once,
/// outside the loop). The passive suspension has no actuator, so no fault acts on it.

#include <string>
#include <vector>

#include "suspsim/actuation/actuation.h"
#include "suspsim/actuation/actuator_fault.h"
#include "suspsim/control/controller_config.h"
#include "suspsim/estimation/kalman_design.h"
#include "suspsim/road/road.h"
#include "suspsim/simulation/simulation_config.h"
#include "suspsim/simulation/trajectory.h"
#include "suspsim/vehicle/half_car.h"
#include "suspsim/vehicle/plant_physics.h"

namespace suspsim {

/// What the controller acts on: the TRUE plant, its road and its faults.
struct Plant {
  HalfCarParams truth;
  MomentArms arms{MomentArms::kConstant};
  PlantPhysics physics;  ///< the paper's linear plant by default
  RoadProfile road;
  FaultSchedule faults;
  ActuatorConfig actuators;  ///< ideal by default
  SensorConfig sensors;      ///< perfect by default
  /// The Kalman filter's assumptions, with sensors.feedback = Feedback::kEstimated (the filter
  /// is designed on the controller's nominal parameters).
  EstimatorConfig estimator;
};

/// Validates the plant (parameters, faults, actuators, sensors) against the configuration:
/// sensor noise and delay need sampled-data control, the delay a multiple of its period.
void Validate(const Plant& plant, const SimulationConfig& config);

struct SimulationResult {
  Trajectory trajectory;
  SimulationStatus status;
};

/// Simulates `controller` (built from nominal parameters) on the true `plant` from x0, handing
/// every logged sample to `sink`; returns how the run ended. Validates plant and settings first
/// (throws std::invalid_argument).
SimulationStatus Simulate(const Plant& plant, const AnyController& controller,
                          const SimulationConfig& config, const HalfCarState& x0, SampleSink& sink);

/// Throws ValidationError (owner "simulation", key log_period_s) when a run of `config` logs
/// more samples than may be kept in memory (1e7, about 4.5 GB); a run that only streams its
/// samples to consumers is limited by Validate(SimulationConfig) alone (1e10 samples).
void ValidateKeptTrajectory(const SimulationConfig& config);

/// The same, keeping the whole trajectory (ValidateKeptTrajectory first).
SimulationResult Simulate(const Plant& plant, const AnyController& controller,
                          const SimulationConfig& config, const HalfCarState& x0);

}  // namespace suspsim
