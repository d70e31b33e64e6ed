#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <stdexcept>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "commands.h"
#include "suspsim/analysis/saturation_episodes.h"
#include "suspsim/io/output.h"
#include "suspsim/io/run_case.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/io/scenario_overrides.h"
#include "suspsim/report/html_reports.h"
#include "suspsim/scenario/scenario.h"

namespace suspsim::cli {

void AddRunOptions(CLI::App& cmd, RunOptions& o) {
  CLI::Option* file = cmd.add_option(
      "file", o.scenario_file,
      "Scenario file (.toml, docs/scenario_format.md) or built-in name; the options below "
      "override its values");
  cmd.add_option("--scenario", o.scenario,
                 "Built-in scenario name (see `suspsim list scenarios`) or .toml file")
      ->capture_default_str()
      ->excludes(file);
  cmd.add_option(
      "--controller", o.controller,
      "passive | backstepping | back-ppf | afppf-printed | afppf | afppf-ftc | "
      "skyhook | groundhook | hybrid | lqr | plugin (default: the scenario's; `suspsim list "
      "controllers`)");
  cmd.add_option("--fault", o.fault,
                 "on: the scenario's fault schedule; off: no fault; scenario: as the scenario says")
      ->check(CLI::IsMember({"on", "off", "scenario"}))
      ->capture_default_str();
  CLI::Option* out =
      cmd.add_option("--out", o.out_dir,
                     "Output folder for trajectory.csv (or trajectory.h5), summary.json and "
                     "scenario.toml");
  cmd.add_option("--format", o.format,
                 "The trajectory file of --out: csv (trajectory.csv) | hdf5 (trajectory.h5, one "
                 "dataset per column; docs/trajectory_files.md)")
      ->check(CLI::IsMember({"csv", "hdf5"}))
      ->capture_default_str()
      ->needs(out);
  cmd.add_flag("--html", o.html,
               "Also write OUT/report.html: one self-contained interactive page (the run's "
               "tables, zoomable figures, the scenario), for a browser, offline")
      ->needs(out);
  cmd.add_option("--integrator", o.integrator, "dopri5 (adaptive, default) | rk4 (fixed step)")
      ->check(CLI::IsMember({"dopri5", "rk4"}));
  cmd.add_option("--step", o.step_s, "RK4 step, s (default 1e-4)")->check(CLI::PositiveNumber);
  cmd.add_option("--rtol", o.rtol, "Dormand-Prince relative tolerance (default 1e-9)")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--duration", o.duration_s, "Horizon, s (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--arms", o.arms, "Pitch moment arms: constant (eq. 1) | exact (c cos psi)")
      ->check(CLI::IsMember({"constant", "exact"}));
  cmd.add_option("--gain", o.gains,
                 "Override a gain of the controller, KEY=VALUE (repeatable): a key of its table "
                 "in the scenario file, e.g. k1_per_s=50 or heave.delta_0=0.05; a key's start up "
                 "to an underscore is enough when it is unique (k1=50)");
  cmd.add_option("--set", o.sets,
                 "Set any scenario key, KEY=VALUE (repeatable, after the options above), e.g. "
                 "plant.truth.sprung_mass_kg=1400, road.type=bump, faults.heave[0].end_s=8");
  cmd.add_flag("--quiet,-q", o.quiet, "Print nothing but errors");
}

namespace {

// Drops the provenance of every value an option changed: it is no longer the paper's (or the
// file's) number.
void DropChangedProvenance(Scenario& s, const Scenario& original) {
  const auto before = ScenarioNumericValues(original);
  std::map<std::string, double> after;
  for (auto& [key, value] : ScenarioNumericValues(s)) after.emplace(std::move(key), value);
  for (const auto& [key, value] : before) {
    const auto it = after.find(key);
    // NaN never compares equal, which is right: a changed NaN is not the file's value
    if (it == after.end() || !(it->second == value)) s.provenance.erase(key);
  }
  s.provenance = ScenarioProvenance(s);
}

Scenario BuildRunScenario(const RunOptions& o) {
  const Scenario original = ResolveScenario(o.scenario_file.empty() ? o.scenario : o.scenario_file);
  Scenario s = original;
  if (!o.controller.empty()) s.controller.kind = ParseControllerKind(o.controller);
  if (o.fault == "off") RemoveFaults(s);
  if (o.fault == "on" && !HasFaults(s)) {
    throw std::invalid_argument(
        fmt::format("--fault on: scenario '{}' has no fault schedule", s.name));
  }
  if (o.integrator == "rk4") s.simulation.integrator = IntegratorKind::kRungeKutta4;
  if (o.integrator == "dopri5") s.simulation.integrator = IntegratorKind::kDormandPrince45;
  if (o.step_s > 0.0) s.simulation.fixed_step_s = o.step_s;
  if (o.rtol > 0.0) s.simulation.relative_tolerance = o.rtol;
  if (o.duration_s > 0.0) s.simulation.duration_s = o.duration_s;
  if (o.arms == "exact") s.arms = MomentArms::kExactCos;
  if (o.arms == "constant") s.arms = MomentArms::kConstant;
  for (const std::string& g : o.gains) ApplyGainOverride(s, g);
  for (const std::string& a : o.sets) ApplySetOverride(s, a);
  DropChangedProvenance(s, original);
  return s;
}

void PrintReport(const RunReport& r, bool drives_actuators) {
  fmt::print("{} / {} / fault {}: {} at t = {:.3f} s ({} steps, {:.1f} ms)\n", r.scenario,
             r.controller,
             !r.fault_enabled   ? "off"
             : drives_actuators ? "on"
                                : "on (no actuator: no effect)",
             TerminationName(r.status.reason), r.status.t_s, r.status.steps, 1e3 * r.wall_time_s);
  fmt::print("{:>8} {:>12} {:>12} {:>14} {:>14} {:>8} {:>8} {:>8} {:>8}\n", "window", "rms_zs_m",
             "rms_psi_rad", "rms_zs_acc", "rms_psi_acc", "rsd_f", "rsd_r", "rtf_f", "rtf_r");
  for (const WindowMetrics& m : r.windows) {
    fmt::print(
        "{:>8} {:>12.4e} {:>12.4e} {:>14.4e} {:>14.4e} {:>8.3f} {:>8.3f} {:>8.3f} {:>8.3f}\n",
        m.window.name, m.rms_zs_m, m.rms_pitch_rad, m.rms_zs_ddot_m_per_s2,
        m.rms_pitch_ddot_rad_per_s2, m.peak_abs_rsd_front, m.peak_abs_rsd_rear,
        m.peak_abs_rtf_front, m.peak_abs_rtf_rear);
  }
}

/// The quarter or full car's table: the body's RMS accelerations and the worst corner's peak RSD
/// and RTF (every metric is in summary.json).
void PrintModelReport(const RunReport& r) {
  fmt::print("{} ({} car) / {} / fault {}: {} at t = {:.3f} s ({} steps, {:.1f} ms)\n", r.scenario,
             ModelName(r.model), r.controller, r.fault_enabled ? "on" : "off",
             TerminationName(r.status.reason), r.status.t_s, r.status.steps, 1e3 * r.wall_time_s);
  const bool full = r.model == VehicleModelKind::kFull;
  fmt::print("{:>8} {:>12} {:>14} {:>14} {:>14} {:>8} {:>8}\n", "window", "rms_zs_m", "rms_zs_acc",
             full ? "rms_theta_acc" : "-", full ? "rms_phi_acc" : "-", "rsd_max", "rtf_max");
  for (const ModelWindowMetrics& m : r.model_windows) {
    double rsd = 0.0;
    double rtf = 0.0;
    for (const auto& [name, value] : m.values) {
      if (name.starts_with("peak_rsd")) rsd = std::max(rsd, value);
      if (name.starts_with("peak_rtf")) rtf = std::max(rtf, value);
    }
    const auto rotation = [&](const char* name) {
      return full ? fmt::format("{:.4e}", m.At(name)) : std::string("-");
    };
    fmt::print("{:>8} {:>12.4e} {:>14.4e} {:>14} {:>14} {:>8.3f} {:>8.3f}\n", m.window.name,
               m.At("rms_z_s_m"), m.At("rms_z_s_ddot_m_per_s2"),
               rotation("rms_theta_ddot_rad_per_s2"), rotation("rms_phi_ddot_rad_per_s2"), rsd,
               rtf);
  }
}

/// The first envelope episodes on stderr, each marked when an actuator was saturated at the
/// time, and the saturation episodes counted; all of them are in summary.json.
void PrintEnvelopeExits(const RunReport& report) {
  constexpr std::size_t kEpisodesShown = 5;
  const std::vector<EnvelopeEpisode>& exits = report.envelope_exits;
  for (std::size_t i = 0; i < exits.size() && i < kEpisodesShown; ++i) {
    const EnvelopeEpisode& e = exits[i];
    const bool saturated =
        report.saturation_episodes && DuringSaturation(e, *report.saturation_episodes);
    fmt::print(stderr,
               "suspsim run: {} error left the performance envelope from t = {:.3f} s to "
               "{:.3f} s (worst |e| - bound = {:.4g}, |e|/bound = {:.3f}){}\n",
               e.channel, e.start_s, e.end_s, e.worst_excess, e.worst_ratio,
               saturated ? ", begun while an actuator was saturated or just after" : "");
  }
  if (exits.size() > kEpisodesShown) {
    double worst = 0.0;
    for (const EnvelopeEpisode& e : exits) worst = std::max(worst, e.worst_ratio);
    fmt::print(stderr,
               "suspsim run: ... {} envelope exits in all, worst |e|/bound = {:.3f} (--out lists "
               "every episode in summary.json)\n",
               exits.size(), worst);
  }
  if (report.saturation_episodes && !report.saturation_episodes->empty()) {
    const std::vector<SaturationEpisode>& episodes = *report.saturation_episodes;
    const std::string exits_outside =
        exits.empty() ? std::string("no envelope exit")
                      : fmt::format("{} of {} envelope exits lie outside them",
                                    ExitsOutsideSaturation(exits, episodes), exits.size());
    fmt::print(stderr,
               "suspsim run: an actuator was asked beyond its force limit in {} episodes, the "
               "first from t = {:.3f} s; {} (summary.json lists the episodes)\n",
               episodes.size(), episodes.front().start_s, exits_outside);
  }
}

}  // namespace

int Run(const RunOptions& o) {
  Scenario scenario;
  try {
    scenario = BuildRunScenario(o);
    Validate(scenario);
  } catch (const std::exception& e) {
    fmt::print(stderr, "suspsim run: {}\n", e.what());
    return kExitBadInput;
  }
  if (scenario.model != VehicleModelKind::kHalf && o.html) {
    fmt::print(stderr,
               "suspsim run: --html: available for the half car only; scenario '{}' has "
               "plant.model = \"{}\" (its trajectory is in trajectory.csv or, with --format "
               "hdf5, trajectory.h5)\n",
               scenario.name, ModelName(scenario.model));
    return kExitBadInput;
  }
  if (o.html && !HtmlReportAvailable()) {
    fmt::print(stderr, "suspsim run: --html: {}\n", HtmlUnavailableMessage());
    return kExitCannotWrite;
  }
  const std::filesystem::path dir(o.out_dir);
  CaseOptions options;
  options.embed_scenario_toml = true;
  options.keep_trajectory = o.html;
  CaseRun result;
  try {
    if (!o.out_dir.empty()) {
      std::filesystem::create_directories(dir);
      if (o.format == "hdf5") {
        options.trajectory_hdf5 = dir / "trajectory.h5";
      } else {
        options.trajectory_csv = dir / "trajectory.csv";
      }
    }
    result = RunCase(scenario, options);
  } catch (const OutputError& e) {
    fmt::print(stderr, "suspsim run: {}\n", e.what());
    return kExitCannotWrite;
  } catch (const std::filesystem::filesystem_error& e) {
    fmt::print(stderr, "suspsim run: {}\n", e.what());
    return kExitCannotWrite;
  } catch (const std::exception& e) {
    fmt::print(stderr, "suspsim run: {}\n", e.what());
    return kExitBadInput;
  }
  const RunReport& report = result.report;
  PrintEnvelopeExits(report);
  if (!result.status.ok()) {
    fmt::print(stderr, "suspsim run: simulation stopped early: {}\n", result.status.message);
  }
  if (!o.out_dir.empty()) {
    try {
      WriteFileAtomically(dir / "summary.json", RunSummaryJson(report));
      WriteFileAtomically(dir / "scenario.toml", report.scenario_toml);
      if (o.html) {
        WriteHtmlReport(dir / "report.html",
                        RunHtmlReport(result.trajectory, result.status, report, scenario));
      }
    } catch (const std::exception& e) {
      fmt::print(stderr, "suspsim run: {}\n", e.what());
      return kExitCannotWrite;
    }
  }
  if (!o.quiet) {
    if (report.model == VehicleModelKind::kHalf) {
      PrintReport(report, DrivesActuators(scenario.controller.kind));
    } else {
      PrintModelReport(report);
    }
  }
  return result.status.ok() ? kExitOk : kExitStoppedEarly;
}

int List(const std::string& what) {
  if (what == "scenarios") {
    for (auto name : BuiltinScenarioNames()) {
      fmt::print("{:<16} {}\n", name, BuiltinScenario(name).description);
    }
    return kExitOk;
  }
  for (const ControllerInfo& info : ControllerCatalogue()) {
    fmt::print("{:<16} {}\n", info.name, info.description);
  }
  return kExitOk;
}

}  // namespace suspsim::cli
