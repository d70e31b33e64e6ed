#pragma once
/// @file scenario.h
/// A scenario holds every value of a run: nominal and true plant parameters, road, faults,
/// controller and gains, integrator and output settings, metric windows and the performance
/// specification. The built-in `paper` scenario, value by value with the source of each, is
/// docs/paper_scenario.md.

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "suspsim/actuation/actuator_fault.h"
#include "suspsim/analysis/metrics.h"
#include "suspsim/base/units.h"
#include "suspsim/control/controller_config.h"
#include "suspsim/control/prescribed_performance.h"
#include "suspsim/road/road.h"
#include "suspsim/simulation/simulator.h"
#include "suspsim/vehicle/half_car.h"
#include "suspsim/vehicle/plant_physics.h"

namespace suspsim {

/// A measured road: CSV of distance_m,height_m, driven at a speed.
struct MeasuredRoadConfig {
  std::filesystem::path csv_path;
  double speed_m_per_s{20.0};
  double spacing_m{0.05};
  bool operator==(const MeasuredRoadConfig&) const = default;
};

/// How the road is specified (the profile itself is built by BuildRoad). BumpRoad and
/// Iso8608Spec take their wheelbase from the true plant when built.
using RoadConfig = std::variant<FlatRoad, SineRoad, BumpRoad, Iso8608Spec, MeasuredRoadConfig>;

struct Scenario {
  std::string name;
  std::string description;
  HalfCarParams nominal;  ///< what controllers are designed with
  HalfCarParams truth;    ///< what the plant integrates
  MomentArms arms{MomentArms::kConstant};
  PlantPhysics physics;  ///< tires, end stops and validity limits of the true plant
  RoadConfig road;
  FaultSchedule faults;       ///< applied to every actuated controller
  ActuatorConfig actuators;   ///< ideal by default
  SensorConfig sensors;       ///< perfect by default
  EstimatorConfig estimator;  ///< the Kalman filter of output feedback (sensors.feedback)
  ControllerConfig controller;
  SimulationConfig simulation;
  HalfCarState initial_state{};
  PerformanceEnvelope heave_envelope;  ///< the performance requirement checked on every run (m)
  PerformanceEnvelope pitch_envelope;  ///< (rad)
  std::vector<TimeWindow> metric_windows;
  /// Dotted file key (e.g. "plant.truth.sprung_mass_kg") -> "paper" | "assumed" | "measured":
  /// where a value comes from; the run summary repeats it (docs/scenario_format.md).
  std::map<std::string, std::string> provenance;
  bool operator==(const Scenario&) const = default;
};

/// Validates every part once: the plants, road, faults, the gains of every controller,
/// actuators, sensors, simulation, initial state, envelopes and metric windows. Throws
/// ValidationError (validation_error.h) whose key is the dotted key of a scenario file
/// ("controller.afppf_ftc.k1_per_s"). A measured road's file is not read (BuildRoad reads it).
void Validate(const Scenario& scenario);

/// Prepares the road profile (synthesises or loads it); the wheelbase is the true one.
RoadProfile BuildRoad(const RoadConfig& road, const HalfCarParams& truth, double duration_s);

/// The true plant of a scenario.
Plant BuildPlant(const Scenario& scenario);

/// Validates, builds plant and controller, simulates.
SimulationResult Simulate(const Scenario& scenario);

}  // namespace suspsim
