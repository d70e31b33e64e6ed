#pragma once
/// @file scenario.h
/// A scenario holds every value of a run: nominal and true plant parameters, road, faults,
/// controller and gains, integrator and output settings, metric windows and the performance
/// specification. The built-in `paper` scenario, value by value with the source of each, is
/// docs/paper_scenario.md.

#include <filesystem>
#include <map>
#include <optional>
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
#include "suspsim/road/two_track.h"
#include "suspsim/sensing/corner_sensor_truth.h"
#include "suspsim/simulation/simulator.h"
#include "suspsim/vehicle/full_car.h"
#include "suspsim/vehicle/half_car.h"
#include "suspsim/vehicle/plant_physics.h"
#include "suspsim/vehicle/quarter_car.h"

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

/// The vehicle model a scenario runs (`plant.model`).
enum class VehicleModelKind { kQuarter, kHalf, kFull };

/// The parameters and initial state of the quarter or the full car (vehicle_model.h): what a
/// scenario of that model has where the half car has `nominal`, `truth` and `initial_state`.
template <class Model>
struct VehicleSetup {
  typename Model::Params nominal;  ///< what controllers are designed with
  typename Model::Params truth;    ///< what the plant integrates
  typename Model::State initial_state{};
  /// The production sensors of output feedback (sensors.feedback = "estimated"), per corner.
  SensorConfigOf<Model> sensors;
  bool operator==(const VehicleSetup&) const = default;
};

struct Scenario {
  std::string name;
  std::string description;
  /// The half car (the paper's, default) or the quarter or full car. The half car's values are
  /// `nominal`, `truth`, `arms`, `physics` and `initial_state`; the others' are in `quarter` and
  /// `full` (and `arms` for the full car). A scenario file holds the chosen model's keys only.
  VehicleModelKind model{VehicleModelKind::kHalf};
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
  VehicleSetup<QuarterCar> quarter;        ///< model = quarter
  VehicleSetup<FullCar> full;              ///< model = full
  RoadSides road_sides{RoadSides::kBoth};  ///< the full car's: which side drives on the road
  RoadTracks road_tracks;                  ///< the full car's: the right track to the left one
  CornerFaults corner_faults;              ///< the full car's single-actuator faults
  PerformanceEnvelope heave_envelope;      ///< the performance requirement checked on every run (m)
  PerformanceEnvelope pitch_envelope;      ///< (rad)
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
/// The same for a wheelbase (m): the rear track's delay is wheelbase / speed.
RoadProfile BuildRoad(const RoadConfig& road, double wheelbase_m, double duration_s);

/// The full car's two tracks: `left` is BuildRoad's profile; `right` is absent when it is the
/// left one (a road of one track, road_tracks.coherence = identical, or another model: the
/// quarter car's one track), else the right track of
/// an ISO 8608 road with road_tracks' coherence (two_track.h; the track width 0 stands for the
/// true front track) or a measured file's second height column. The wheelbase is the full car's.
struct TrackProfiles {
  RoadProfile left;
  std::optional<RoadProfile> right;
};
TrackProfiles BuildTracks(const Scenario& scenario);

/// Whether a scenario has any fault (its schedule or, for the full car, a corner's).
bool HasFaults(const Scenario& scenario) noexcept;
/// Removes every fault (`--fault off`).
void RemoveFaults(Scenario& scenario) noexcept;

/// `plant.model`'s spelling: "quarter", "half", "full".
std::string_view ModelName(VehicleModelKind model) noexcept;
/// Whether a controller kind runs on a vehicle model (every kind on the half car; on the
/// quarter and the full car: passive, backstepping, back-ppf, skyhook, groundhook, hybrid).
bool IsAvailableFor(VehicleModelKind model, ControllerKind kind) noexcept;
/// The true wheelbase c + d the road's rear track is delayed by (the quarter car drives on the
/// front track; its scenario's rear track is the half car's).
double WheelbaseOf(const Scenario& scenario) noexcept;

/// The true plant of a scenario.
Plant BuildPlant(const Scenario& scenario);

/// Validates, builds plant and controller, simulates.
SimulationResult Simulate(const Scenario& scenario);

}  // namespace suspsim
