#include "suspsim/io/run_case.h"

#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "suspsim/analysis/metrics.h"
#include "suspsim/io/hdf5_trajectory.h"
#include "suspsim/io/output.h"
#include "suspsim/io/scenario_io.h"
#include "vehicle_case.h"

namespace suspsim {

std::vector<double> ColumnTrajectory::Column(std::string_view name) const {
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] != name) continue;
    std::vector<double> out;
    out.reserve(num_rows());
    for (std::size_t r = 0; r < num_rows(); ++r) out.push_back(values[r * columns.size() + c]);
    return out;
  }
  throw std::out_of_range(fmt::format("no column '{}' in the trajectory", name));
}

CaseRun RunCase(const Scenario& scenario, const CaseOptions& options) {
  if (scenario.model != VehicleModelKind::kHalf) return detail::RunVehicleCase(scenario, options);
  const auto t0 = std::chrono::steady_clock::now();
  // inputs first (errors of the scenario), then the outputs (errors of the file system)
  Validate(scenario);
  if (options.keep_trajectory) ValidateKeptTrajectory(scenario.simulation);
  const bool external = static_cast<bool>(options.external_law);
  std::shared_ptr<ExternalLaw> law = external ? options.external_law() : nullptr;
  const std::string law_name = law ? law->Name() : std::string();
  const AnyController controller =
      external ? AnyController(ExternalController(std::move(law), scenario.nominal))
               : MakeController(scenario.controller, scenario.nominal);
  const std::string controller_name =
      external ? options.external_law_name : std::string(ControllerName(scenario.controller.kind));
  const Plant plant = BuildPlant(scenario);

  WindowMetricsSink metrics(scenario.metric_windows);
  EnvelopeExitSink exits(scenario.heave_envelope, scenario.pitch_envelope);
  PlantEventSink plant_events;
  SaturationEpisodeSink saturation;
  const bool force_limited = scenario.actuators.max_force_N > 0.0;
  EstimationErrorSink estimation;
  ExtraColumns extra = ExtraColumnsOf(scenario);
  // the scenario's kind may be passive, but an outside law is actuated: with output feedback
  // the simulation runs the estimator for it, whose columns the files must then have
  if (external) extra.estimate = scenario.sensors.feedback == Feedback::kEstimated;
  std::vector<SampleSink*> sinks{&metrics, &exits};
  if (extra.physics) sinks.push_back(&plant_events);
  if (force_limited) sinks.push_back(&saturation);
  if (extra.estimate) sinks.push_back(&estimation);
  std::optional<TrajectoryCsvWriter> csv;
  if (!options.trajectory_csv.empty()) {
    csv.emplace(options.trajectory_csv, scenario.heave_envelope, scenario.pitch_envelope, extra);
    sinks.push_back(&*csv);
  }
  std::optional<Hdf5TrajectoryWriter> hdf5;
  if (!options.trajectory_hdf5.empty()) {
    Hdf5Attributes attributes = CaseAttributes(scenario);
    for (Hdf5Attribute& a : attributes) {
      if (a.name == "controller") a.value = controller_name;
    }
    hdf5.emplace(options.trajectory_hdf5,
                 HalfCarColumns(scenario.heave_envelope, scenario.pitch_envelope, extra),
                 attributes);
    sinks.push_back(&*hdf5);
  }
  CaseRun result;
  TrajectoryRecorder recorder(result.trajectory);
  if (options.keep_trajectory) sinks.push_back(&recorder);
  SampleFanout fanout(std::move(sinks));

  result.status = Simulate(plant, controller, scenario.simulation, scenario.initial_state, fanout);
  if (csv) csv->Commit();
  if (hdf5) hdf5->Commit();

  RunReport& r = result.report;
  r.status = result.status;
  r.windows = metrics.Finish();
  r.envelope_exits = exits.Finish();
  if (force_limited) r.saturation_episodes = saturation.Finish();
  r.scenario = scenario.name;
  r.controller = controller_name;
  r.fault_enabled = !scenario.faults.empty();
  r.provenance = scenario.provenance;
  if (extra.physics) r.plant_events = plant_events.events();
  if (extra.estimate) r.estimation = estimation.Finish();
  if (options.embed_scenario_toml) {
    r.scenario_toml = SaveScenarioToString(scenario);
    if (external) {
      // the file stays loadable, and says that its [controller] is not what ran
      r.scenario_toml = fmt::format(
          "# This run's controller was {} (\"{}\"), not the [controller] below, which is the\n"
          "# scenario's own.\n{}",
          law_name, controller_name, r.scenario_toml);
    }
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

std::vector<std::string> WindowMetricNames(const Scenario& scenario) {
  if (scenario.model != VehicleModelKind::kHalf) return detail::VehicleMetricNames(scenario);
  std::vector<std::string> names;
  for (const auto& [name, value] : MetricFields(WindowMetrics{})) names.emplace_back(name);
  return names;
}

}  // namespace suspsim
