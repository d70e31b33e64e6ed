#include "suspsim/io/output.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

namespace suspsim {

std::vector<std::string> TrajectoryColumns() {
  std::vector<std::string> names;
  HalfCarColumns({}, {}).VisitFixed(
      Sample{}, [&](std::string_view name, double) { names.emplace_back(name); });
  if (names.size() != kNumTrajectoryColumns) {
    throw std::logic_error("TrajectoryColumns: kNumTrajectoryColumns is out of date");
  }
  return names;
}

std::array<double, kNumTrajectoryColumns> TrajectoryRow(const Sample& s,
                                                        const PerformanceEnvelope& heave,
                                                        const PerformanceEnvelope& pitch) {
  std::array<double, kNumTrajectoryColumns> row{};
  std::size_t i = 0;
  HalfCarColumns(heave, pitch).VisitFixed(s, [&](std::string_view, double value) {
    if (i < row.size()) row[i] = value;
    ++i;
  });
  return row;
}

std::string TrajectoryCsv(const Trajectory& trajectory, const PerformanceEnvelope& heave,
                          const PerformanceEnvelope& pitch, ExtraColumns extra) {
  HalfCarColumns columns(heave, pitch, extra);
  columns.SetSignalNames(trajectory.signal_names);
  std::string out;
  const auto row = [&](const Sample& s, bool header) {
    bool first = true;
    columns.Visit(s, [&](std::string_view name, double value) {
      if (!first) out.push_back(',');
      if (header) {
        out.append(name);
      } else {
        detail::AppendCsvNumber(out, value);
      }
      first = false;
    });
    out.push_back('\n');
  };
  row(Sample{}, true);
  for (const Sample& s : trajectory.samples) row(s, false);
  return out;
}

ExtraColumns ExtraColumnsOf(const Scenario& scenario) noexcept {
  return {.physics = scenario.physics.changes_dynamics(),
          .estimate = scenario.sensors.feedback == Feedback::kEstimated &&
                      scenario.controller.kind != ControllerKind::kPassive};
}

TrajectoryCsvWriter::TrajectoryCsvWriter(const std::filesystem::path& path,
                                         const PerformanceEnvelope& heave,
                                         const PerformanceEnvelope& pitch, ExtraColumns extra)
    : writer_(path, HalfCarColumns(heave, pitch, extra)) {}

RunReport MakeRunReport(const SimulationResult& result, const std::vector<TimeWindow>& windows,
                        const PerformanceEnvelope& heave, const PerformanceEnvelope& pitch) {
  RunReport r;
  r.status = result.status;
  r.windows = ComputeAllWindowMetrics(result.trajectory, windows);  // comfort filters run once
  r.envelope_exits = FindEnvelopeExits(result.trajectory, heave, pitch);
  return r;
}

std::vector<std::pair<std::string_view, double>> MetricFields(const WindowMetrics& m) {
  std::vector<std::pair<std::string_view, double>> fields;
  VisitMetricFields(m,
                    [&](std::string_view name, double value) { fields.emplace_back(name, value); });
  return fields;
}

std::string RunSummaryJson(const RunReport& r) {
  nlohmann::ordered_json j;
  j["scenario"] = r.scenario;
  j["controller"] = r.controller;
  j["fault"] = r.fault_enabled;
  // the half car's summaries read as they did before the other models existed
  if (r.model != VehicleModelKind::kHalf) j["model"] = std::string(ModelName(r.model));
  j["status"] = {{"reason", std::string(TerminationName(r.status.reason))},
                 {"ok", r.status.ok()},
                 {"t_s", r.status.t_s},
                 {"message", r.status.message},
                 {"steps", r.status.steps},
                 {"rhs_evaluations", r.status.rhs_evaluations}};
  j["wall_time_s"] = r.wall_time_s;
  auto& windows = j["metrics"];
  windows = nlohmann::ordered_json::array();
  // the half car's metrics or the other models' (one of the two lists is empty)
  const auto add_window = [&windows](const TimeWindow& window, int num_samples,
                                     const auto& values) {
    nlohmann::ordered_json w;
    w["window"] = window.name;
    w["start_s"] = window.start_s;
    w["end_s"] = window.end_s;
    w["num_samples"] = num_samples;
    for (const auto& [name, value] : values) w[std::string(name)] = value;
    windows.push_back(w);
  };
  for (const WindowMetrics& m : r.windows) add_window(m.window, m.num_samples, MetricFields(m));
  for (const ModelWindowMetrics& m : r.model_windows) {
    add_window(m.window, m.num_samples, m.values);
  }
  auto& exits = j["envelope_exits"];
  exits = nlohmann::ordered_json::array();
  for (const EnvelopeEpisode& e : r.envelope_exits) {
    nlohmann::ordered_json exit = {{"channel", e.channel},
                                   {"start_s", e.start_s},
                                   {"end_s", e.end_s},
                                   {"worst_excess", e.worst_excess},
                                   {"worst_ratio", e.worst_ratio}};
    // with a force limit, whether an actuator was short of the force at the time
    if (r.saturation_episodes) {
      exit["during_saturation"] = DuringSaturation(e, *r.saturation_episodes);
    }
    exits.push_back(exit);
  }
  if (r.saturation_episodes) {
    auto& episodes = j["saturation_episodes"];
    episodes = nlohmann::ordered_json::array();
    for (const SaturationEpisode& e : *r.saturation_episodes) {
      episodes.push_back({{"actuator", e.actuator},
                          {"start_s", e.start_s},
                          {"end_s", e.end_s},
                          {"peak_command_N", e.peak_command_N}});
    }
  }
  if (!r.provenance.empty()) {
    auto& prov = j["provenance"];
    prov = nlohmann::ordered_json::object();
    for (const auto& [key, source] : r.provenance) prov[key] = source;
  }
  if (r.plant_events) {
    auto& plant = j["plant_events"];
    for (const auto& [name, w] :
         {std::pair{"front", r.plant_events->front}, std::pair{"rear", r.plant_events->rear}}) {
      plant[name] = {{"airborne_time_s", w.airborne_time_s},
                     {"liftoff_episodes", w.liftoff_episodes},
                     {"end_stop_time_s", w.stop_time_s},
                     {"peak_end_stop_force_N", w.peak_stop_force_N}};
    }
  }
  if (r.estimation) {
    auto& est = j["estimation_error"];
    for (std::size_t i = 0; i < kNumHalfCarStates; ++i) {
      est[std::string(kStateKeys[i])] = {{"rms", r.estimation->rms[i]},
                                         {"max_abs", r.estimation->max_abs[i]}};
    }
  }
  if (!r.scenario_toml.empty()) j["scenario_toml"] = r.scenario_toml;
  return j.dump(2) + "\n";
}

}  // namespace suspsim
