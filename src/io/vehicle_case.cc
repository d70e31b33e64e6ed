// RunCase for the quarter and the full car: the blocks of vehicle_model.h, vehicle_laws.h and
// vehicle_actuation.h in the one closed loop, every consumer fed from the model's columns.
#include "vehicle_case.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "suspsim/actuation/ideal_actuation.h"
#include "suspsim/actuation/vehicle_actuation.h"
#include "suspsim/analysis/column_metrics.h"
#include "suspsim/analysis/saturation_episodes.h"
#include "suspsim/control/vehicle_laws.h"
#include "suspsim/io/hdf5_trajectory.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/simulation/closed_loop.h"
#include "suspsim/simulation/csv_writer.h"
#include "suspsim/simulation/vehicle_columns.h"
#include "suspsim/simulation/vehicle_sensing_blocks.h"

namespace suspsim::detail {
namespace {

const VehicleSetup<QuarterCar>& SetupOf(const Scenario& s, const QuarterCar*) { return s.quarter; }
const VehicleSetup<FullCar>& SetupOf(const Scenario& s, const FullCar*) { return s.full; }

QuarterCar TrueModel(const Scenario& s, const QuarterCar*) {
  return QuarterCar(s.quarter.truth, s.physics);
}
FullCar TrueModel(const Scenario& s, const FullCar*) {
  return FullCar(s.full.truth, s.arms, s.physics);
}

/// The model the controllers and the estimator are designed with: the nominal parameters,
/// bilateral tires, no end stops, constant arms.
QuarterCar NominalLinearModel(const Scenario& s, const QuarterCar*) {
  return QuarterCar(s.quarter.nominal);
}
FullCar NominalLinearModel(const Scenario& s, const FullCar*) {
  return FullCar(s.full.nominal, MomentArms::kConstant);
}

VehicleColumns<QuarterCar> ColumnsOf(const Scenario& s, const QuarterCar*) {
  return {s.quarter.truth, s.heave_envelope, s.physics};
}
VehicleColumns<FullCar> ColumnsOf(const Scenario& s, const FullCar*) {
  return {s.full.truth, s.arms, s.heave_envelope, s.pitch_envelope, s.physics};
}

/// The plant with the validity limits of plant_physics.h (the half car's, per corner): without
/// end stops a deflection beyond validity_deflection_factor z_M, and an actuator force beyond
/// validity_force_N, stop the run as physically invalid.
template <class Model>
class CheckedPlant : public VehicleRoadPlant<Model> {
 public:
  CheckedPlant(VehicleRoadPlant<Model> plant, const PlantPhysics& physics)
      : VehicleRoadPlant<Model>(std::move(plant)), physics_(physics) {}

  std::string PhysicalViolation(const VehicleSample<Model>& s) const {
    const Model& model = this->model();
    // with end stops the stroke is the stops' to limit
    const double deflection_limit =
        physics_.end_stops == EndStops::kNone
            ? physics_.validity_deflection_factor * model.params().stroke_limit_m
            : 0.0;
    std::array<double, detail::kNumActuators<typename Model::Forces>> deflection{};
    if constexpr (std::is_same_v<Model, QuarterCar>) {
      deflection[0] = model.Outputs(s.x, s.road).deflection_m;
    } else {
      deflection = model.SuspensionOf(s.x).deflection_m;
    }
    for (std::size_t i = 0; i < deflection.size(); ++i) {
      if (deflection_limit > 0.0 && std::abs(deflection[i]) > deflection_limit) {
        return fmt::format(
            "the {} suspension deflection {:.4g} m exceeds {} z_M = {:.4g} m "
            "(plant.validity_deflection_factor, without end stops)",
            CornerName(i), deflection[i], physics_.validity_deflection_factor, deflection_limit);
      }
      const double force = detail::ForceOf(s.forces, static_cast<int>(i));
      if (physics_.validity_force_N > 0.0 && std::abs(force) > physics_.validity_force_N) {
        return fmt::format(
            "the {} actuator force {:.4g} N exceeds {:.4g} N (plant.validity_force_N)",
            CornerName(i), force, physics_.validity_force_N);
      }
    }
    return {};
  }

 private:
  static std::string_view CornerName(std::size_t i) {
    if constexpr (std::is_same_v<Model, QuarterCar>) {
      static_cast<void>(i);
      return "quarter car's";
    } else {
      return kCornerKeys[i];
    }
  }
  PlantPhysics physics_;
};

/// Every consumer of a run: the window metrics, the envelope exits (heave, and pitch and roll
/// for the full car), the CSV file and the kept rows, all from one visit of the columns per sample.
template <class Model>
class CaseConsumer {
 public:
  using Sample = VehicleSample<Model>;
  CaseConsumer(const Scenario& s, const CaseOptions& options)
      : columns_(ColumnsOf(s, static_cast<const Model*>(nullptr))),
        names_(ColumnNames<Model>(columns_)),
        metrics_(s.metric_windows, names_),
        keep_(options.keep_trajectory),
        force_limit_N_(s.actuators.max_force_N) {
    trackers_.emplace_back("heave", s.heave_envelope);
    if constexpr (std::is_same_v<Model, FullCar>) {
      // the PPF laws regulate roll in the pitch channel's envelope (vehicle_laws.h)
      trackers_.emplace_back("pitch", s.pitch_envelope);
      trackers_.emplace_back("roll", s.pitch_envelope);
    }
    if (!options.trajectory_csv.empty()) csv_.emplace(options.trajectory_csv, columns_);
    if (!options.trajectory_hdf5.empty()) {
      hdf5_.emplace(options.trajectory_hdf5, names_, CaseAttributes(s));
    }
    row_.reserve(names_.size());
    if (force_limit_N_ > 0.0) {
      for (std::size_t i = 0; i < kActuators; ++i) {
        if constexpr (std::is_same_v<Model, QuarterCar>) {
          saturation_.emplace_back("actuator");
        } else {
          saturation_.emplace_back(std::string(kCornerSuffixes[i]));
        }
      }
    }
  }
  void Begin(const StreamInfo& info) {
    if (csv_) csv_->Begin(info);
    if (hdf5_) hdf5_->Begin(info.num_samples);
  }
  void Consume(const Sample& s) {
    row_.clear();
    columns_.Visit(s, [this](std::string_view, double v) { row_.push_back(v); });
    metrics_.Add(row_);
    // tracker c follows body channel c, whose coordinate is state 2 c
    for (std::size_t c = 0; c < trackers_.size(); ++c) trackers_[c].Add(s.t_s, s.x[2 * c], exits_);
    // the actuation's rule (vehicle_actuation.h): a command beyond the limit saturates
    for (std::size_t i = 0; i < saturation_.size(); ++i) {
      const double asked = detail::ForceOf(s.commanded, static_cast<int>(i));
      saturation_[i].Add(s.t_s, std::abs(asked) > force_limit_N_, asked, saturated_);
    }
    if (csv_) csv_->Consume(s);
    if (hdf5_) hdf5_->Add(row_);
    if (keep_) kept_.insert(kept_.end(), row_.begin(), row_.end());
  }
  void Finish(CaseRun& run) {
    if (csv_) csv_->Commit();
    if (hdf5_) hdf5_->Commit();
    run.report.model_windows = metrics_.Finish();
    for (EnvelopeTracker& t : trackers_) t.Close(exits_);
    std::sort(exits_.begin(), exits_.end(), [](const EnvelopeEpisode& a, const EnvelopeEpisode& b) {
      return a.start_s < b.start_s;
    });
    run.report.envelope_exits = std::move(exits_);
    if (force_limit_N_ > 0.0) {
      for (SaturationTracker& t : saturation_) t.Close(saturated_);
      SortByStart(saturated_);
      run.report.saturation_episodes = std::move(saturated_);
    }
    if (keep_) run.model_trajectory = {names_, std::move(kept_)};
  }

 private:
  VehicleColumns<Model> columns_;
  std::vector<std::string> names_;
  ColumnMetrics metrics_;
  std::vector<EnvelopeTracker> trackers_;
  std::vector<EnvelopeEpisode> exits_;
  static constexpr std::size_t kActuators =
      static_cast<std::size_t>(detail::kNumActuators<typename Model::Forces>);
  std::vector<SaturationTracker> saturation_;
  std::vector<SaturationEpisode> saturated_;
  std::optional<CsvWriter<Sample, VehicleColumns<Model>>> csv_;
  std::optional<Hdf5RowWriter> hdf5_;  ///< the same rows as the CSV
  bool keep_;
  double force_limit_N_;  ///< the actuators' |F| limit; 0: unlimited, no episodes
  std::vector<double> row_;
  std::vector<double> kept_;
};

/// The times where either track's input is not smooth, sorted, without duplicates.
std::vector<double> Breakpoints(const TrackProfiles& tracks, double duration_s) {
  std::vector<double> t = RoadBreakpoints(tracks.left, duration_s);
  if (tracks.right) {
    const std::vector<double> right = RoadBreakpoints(*tracks.right, duration_s);
    t.insert(t.end(), right.begin(), right.end());
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end()), t.end());
  }
  return t;
}

template <class Model>
CaseRun RunModel(const Scenario& s, const CaseOptions& options) {
  const Model* tag = nullptr;
  const VehicleSetup<Model>& setup = SetupOf(s, tag);
  const TrackProfiles tracks = BuildTracks(s);
  const PreparedRoad road(tracks.left);
  std::optional<PreparedRoad> right;
  if (tracks.right) right.emplace(*tracks.right);
  const CheckedPlant<Model> plant(
      VehicleRoadPlant<Model>(TrueModel(s, tag),
                              TrackRoad<Model>{&road, s.road_sides, right ? &*right : nullptr},
                              Breakpoints(tracks, s.simulation.duration_s)),
      s.physics);
  CaseConsumer<Model> consumer(s, options);
  CaseRun run;
  // The sensing stage (Validate(Scenario) has checked it against the control period): the
  // Kalman estimate from the production sensors, the exact state delayed, or the exact state.
  // (The passive suspension drives no actuator: it needs no estimate, as on the half car.)
  std::optional<KalmanDesign> kalman;
  if (s.sensors.feedback == Feedback::kEstimated && s.controller.kind != ControllerKind::kPassive) {
    kalman = DesignCornerKalman(NominalLinearModel(s, tag), setup.sensors, s.estimator,
                                s.simulation.control_period_s);
  }
  const auto simulate = [&](const auto& law, bool actuated) {
    const VehicleActuation<Model> actuation(s.actuators, s.faults, s.corner_faults, setup.truth,
                                            actuated);
    const IdentityAllocation<typename Model::Forces> allocation;
    if (kalman) {
      CornerSensors<Model> sensors(TrueModel(s, tag), setup.sensors, s.sensors,
                                   s.simulation.control_period_s);
      CornerKalmanEstimator<Model> estimator(*kalman, s.actuators);
      return SimulateClosedLoop(plant, law, allocation, actuation, sensors, estimator, s.simulation,
                                setup.initial_state, consumer);
    }
    if (s.sensors.delay_s > 0.0) {
      DelayedStateSensors<typename Model::State> sensors(s.sensors.delay_s,
                                                         s.simulation.control_period_s);
      StateFeedback<typename Model::State> estimator;
      return SimulateClosedLoop(plant, law, allocation, actuation, sensors, estimator, s.simulation,
                                setup.initial_state, consumer);
    }
    return SimulateClosedLoop(plant, law, allocation, actuation, s.simulation, setup.initial_state,
                              consumer);
  };
  const ControllerConfig& c = s.controller;
  switch (c.kind) {
    case ControllerKind::kPassive: run.status = simulate(VehiclePassive<Model>{}, false); break;
    case ControllerKind::kBackstepping:
      run.status = simulate(
          VehicleBackstepping<Model>(BacksteppingChannel(c.backstepping), setup.nominal), true);
      break;
    case ControllerKind::kBacksteppingPpf:
      run.status = simulate(
          VehicleBacksteppingPpf<Model>(BackPpfChannel(c.backstepping_ppf), setup.nominal), true);
      break;
    case ControllerKind::kAfppfPrinted:
    case ControllerKind::kAfppf: {
      const AfppfLaw law =
          c.kind == ControllerKind::kAfppfPrinted ? AfppfLaw::kPrinted : AfppfLaw::kConsistent;
      run.status = simulate(
          VehicleAdaptiveFuzzyPpf<Model>(AdaptiveFuzzyPpfChannel(law, c.afppf), setup.nominal),
          true);
      break;
    }
    case ControllerKind::kAfppfFtc:
      run.status =
          simulate(VehicleAfppfFtc<Model>(AfppfFtcChannel(c.afppf_ftc), setup.nominal), true);
      break;
    case ControllerKind::kSkyhook:
      run.status =
          simulate(VehicleHookDamping<Model>(CoefficientsOf(c.skyhook), setup.nominal), true);
      break;
    case ControllerKind::kGroundhook:
      run.status =
          simulate(VehicleHookDamping<Model>(CoefficientsOf(c.groundhook), setup.nominal), true);
      break;
    case ControllerKind::kHybrid:
      run.status =
          simulate(VehicleHookDamping<Model>(CoefficientsOf(c.hybrid), setup.nominal), true);
      break;
    default:
      // Validate(Scenario) refuses the others (IsAvailableFor)
      throw std::invalid_argument(
          fmt::format("controller.kind: {} is not available for plant.model = {}",
                      ControllerName(c.kind), ModelName(s.model)));
  }
  consumer.Finish(run);
  return run;
}

/// The metric names of the model's columns: a ColumnMetrics fed no row still names every metric.
template <class Model>
std::vector<std::string> MetricNamesOf(const Scenario& s) {
  const std::vector<std::string> columns =
      ColumnNames<Model>(ColumnsOf(s, static_cast<const Model*>(nullptr)));
  ColumnMetrics metrics({TimeWindow{"names", 0.0, 0.0}}, columns);
  std::vector<ModelWindowMetrics> windows = metrics.Finish();  // kept: the loop reads into it
  std::vector<std::string> names;
  for (auto& [name, value] : windows.front().values) names.push_back(std::move(name));
  return names;
}

}  // namespace

std::vector<std::string> VehicleMetricNames(const Scenario& scenario) {
  return scenario.model == VehicleModelKind::kQuarter ? MetricNamesOf<QuarterCar>(scenario)
                                                      : MetricNamesOf<FullCar>(scenario);
}

CaseRun RunVehicleCase(const Scenario& scenario, const CaseOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  Validate(scenario);
  if (options.external_law) {
    throw std::invalid_argument(
        fmt::format("an external law runs on the half car only; scenario '{}' has plant.model = {}",
                    scenario.name, ModelName(scenario.model)));
  }
  if (options.keep_trajectory) ValidateKeptTrajectory(scenario.simulation);
  CaseRun run = scenario.model == VehicleModelKind::kQuarter
                    ? RunModel<QuarterCar>(scenario, options)
                    : RunModel<FullCar>(scenario, options);
  RunReport& r = run.report;
  r.status = run.status;
  r.model = scenario.model;
  r.scenario = scenario.name;
  r.controller = std::string(ControllerName(scenario.controller.kind));
  r.fault_enabled = HasFaults(scenario);
  r.provenance = scenario.provenance;
  if (options.embed_scenario_toml) r.scenario_toml = SaveScenarioToString(scenario);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

}  // namespace suspsim::detail
