#include "suspsim/report/paper.h"

#include "suspsim/io/run_case.h"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace suspsim {
namespace {

double ExitSeconds(const RunReport& r, const char* channel, double dt) {
  double total = 0.0;
  for (const EnvelopeEpisode& e : r.envelope_exits) {
    if (e.channel == channel) total += e.end_s - e.start_s + dt;
  }
  return total;
}

double WorstRatio(const RunReport& r) {
  double worst = 0.0;
  for (const EnvelopeEpisode& e : r.envelope_exits) worst = std::max(worst, e.worst_ratio);
  return worst;
}

std::string Fault(bool on) { return on ? "on" : "off"; }

}  // namespace

const PaperCase* FindPaperCase(const std::vector<PaperCase>& cases, ControllerKind kind,
                               bool fault) {
  for (const PaperCase& c : cases) {
    if (c.controller == kind && c.fault == fault) return &c;
  }
  return nullptr;
}

std::string PaperCaseStem(const PaperCase& c) {
  return fmt::format("{}_fault-{}", ControllerName(c.controller), Fault(c.fault));
}

std::vector<PaperCase> RunPaperCases(const Scenario& scenario, const PaperProgress& progress) {
  std::vector<PaperCase> cases;
  // the paper's six, and the scenario's own plugin as a seventh contender
  std::vector<ControllerInfo> contenders;
  for (const ControllerInfo& info : ControllerCatalogue()) {
    if (info.in_paper || (info.kind == ControllerKind::kPlugin &&
                          scenario.controller.kind == ControllerKind::kPlugin)) {
      contenders.push_back(info);
    }
  }
  const int total = static_cast<int>(2 * contenders.size());
  for (bool fault : {false, true}) {
    for (const ControllerInfo& info : contenders) {
      Scenario s = scenario;
      s.controller.kind = info.kind;
      if (!fault) s.faults = FaultSchedule{};
      PaperCase c;
      c.controller = info.kind;
      c.fault = fault;
      CaseOptions options;
      options.keep_trajectory = true;  // the per-run CSVs and the figures
      CaseRun run = RunCase(s, options);
      c.result = SimulationResult{std::move(run.trajectory), run.status};
      c.report = std::move(run.report);
      c.report.controller = std::string(info.name);
      c.report.fault_enabled = fault;
      cases.push_back(std::move(c));
      if (progress) progress(static_cast<int>(cases.size()), total, cases.back());
    }
  }
  return cases;
}

Reduction AccelerationReduction(const WindowMetrics& value, const WindowMetrics& reference) {
  return {PercentReduction(value.rms_zs_ddot_m_per_s2, reference.rms_zs_ddot_m_per_s2),
          PercentReduction(value.rms_pitch_ddot_rad_per_s2, reference.rms_pitch_ddot_rad_per_s2)};
}

std::string PaperSummaryCsv(const std::vector<PaperCase>& cases) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out, "controller,fault,window,start_s,end_s,status");
  const WindowMetrics empty;
  for (const auto& [name, value] : MetricFields(empty)) fmt::format_to(out, ",{}", name);
  fmt::format_to(out,
                 ",heave_acc_reduction_vs_back_ppf_pct,pitch_acc_reduction_vs_back_ppf_pct,"
                 "heave_acc_reduction_vs_passive_pct,pitch_acc_reduction_vs_passive_pct,"
                 "envelope_exits,envelope_exit_heave_s,envelope_exit_pitch_s,"
                 "envelope_worst_ratio,wall_time_s\n");
  for (const PaperCase& c : cases) {
    const PaperCase* ppf = FindPaperCase(cases, ControllerKind::kBacksteppingPpf, c.fault);
    const PaperCase* passive = FindPaperCase(cases, ControllerKind::kPassive, c.fault);
    for (std::size_t i = 0; i < c.report.windows.size(); ++i) {
      const WindowMetrics& m = c.report.windows[i];
      fmt::format_to(out, "{},{},{},{},{},{}", ControllerName(c.controller), Fault(c.fault),
                     m.window.name, m.window.start_s, m.window.end_s,
                     TerminationName(c.result.status.reason));
      for (const auto& [name, value] : MetricFields(m)) fmt::format_to(out, ",{:.8g}", value);
      const Reduction vs_ppf = AccelerationReduction(m, ppf->report.windows[i]);
      const Reduction vs_passive = AccelerationReduction(m, passive->report.windows[i]);
      const double dt =
          c.result.trajectory.samples.size() > 1
              ? c.result.trajectory.samples[1].t_s - c.result.trajectory.samples[0].t_s
              : 0.0;
      fmt::format_to(out, ",{:.4f},{:.4f},{:.4f},{:.4f},{},{:.3f},{:.3f},{:.4f},{:.4f}\n",
                     vs_ppf.heave_percent, vs_ppf.pitch_percent, vs_passive.heave_percent,
                     vs_passive.pitch_percent, c.report.envelope_exits.size(),
                     ExitSeconds(c.report, "heave", dt), ExitSeconds(c.report, "pitch", dt),
                     WorstRatio(c.report), c.report.wall_time_s);
    }
  }
  return fmt::to_string(b);
}

std::string PaperSummaryMarkdown(const std::vector<PaperCase>& cases, const Scenario& scenario) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out, "# suspsim paper: scenario `{}`\n\n{}\n\n", scenario.name,
                 scenario.description);
  fmt::format_to(out,
                 "Metrics are over the named windows (samples every {} s). RSD and RTF use the "
                 "TRUE masses; RTF(13) is the paper's eq. (13), RTF f/r the per-wheel ratio "
                 "(errata E7); a per-wheel value >= 1 means the wheel would lift off. "
                 "Accelerations are of the sprung mass.\n\n",
                 scenario.simulation.log_period_s);
  std::vector<std::string> assumed;
  for (const auto& [key, source] : scenario.provenance) {
    if (source != "paper") assumed.push_back(fmt::format("`{}` ({})", key, source));
  }
  if (!assumed.empty()) {
    fmt::format_to(out,
                   "Values the paper does not give (every other tagged value is the paper's; "
                   "`suspsim dump paper` shows all): {}.\n\n",
                   fmt::join(assumed, ", "));
  }
  if (cases.empty()) return fmt::to_string(b);
  const std::size_t num_windows = cases.front().report.windows.size();
  for (std::size_t i = 0; i < num_windows; ++i) {
    const TimeWindow& w = cases.front().report.windows[i].window;
    fmt::format_to(out, "## Window {} ({} s to {} s)\n\n", w.name, w.start_s, w.end_s);
    fmt::format_to(out,
                   "| controller | fault | RMS z_s (m) | RMS psi (rad) | RMS z_s'' (m/s^2) | "
                   "RMS psi'' (rad/s^2) | peak z_s'' | peak psi'' | peak RSD f | peak RSD r | "
                   "peak RTF(13) | peak RTF f | peak RTF r | RMS F_v (N) | RMS F_psi (N m) | "
                   "RMS F_uf (N) | RMS F_ur (N) |\n");
    fmt::format_to(out, "|---|---|");
    for (int col = 0; col < 15; ++col) fmt::format_to(out, "---:|");
    fmt::format_to(out, "\n");
    for (const PaperCase& c : cases) {
      const WindowMetrics& m = c.report.windows[i];
      fmt::format_to(out,
                     "| {} | {} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {:.3f} | "
                     "{:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.4g} | {:.4g} | {:.4g} | {:.4g} |\n",
                     ControllerName(c.controller), Fault(c.fault), m.rms_zs_m, m.rms_pitch_rad,
                     m.rms_zs_ddot_m_per_s2, m.rms_pitch_ddot_rad_per_s2, m.peak_zs_ddot_m_per_s2,
                     m.peak_pitch_ddot_rad_per_s2, m.peak_abs_rsd_front, m.peak_abs_rsd_rear,
                     m.peak_abs_rtf_sum, m.peak_abs_rtf_front, m.peak_abs_rtf_rear,
                     m.rms_heave_force_N, m.rms_pitch_moment_Nm, m.rms_front_force_N,
                     m.rms_rear_force_N);
    }
    fmt::format_to(out,
                   "\nReduction of RMS acceleration, percent (positive = lower than the "
                   "reference; the paper claims {} % for the proposed law against Back-PPF):\n\n",
                   kPaperClaimedReductionPercent);
    fmt::format_to(
        out,
        "| controller | fault | heave vs back-ppf | pitch vs back-ppf | heave vs passive "
        "| pitch vs passive | paper's claim |\n|---|---|---:|---:|---:|---:|---:|\n");
    for (const PaperCase& c : cases) {
      const WindowMetrics& m = c.report.windows[i];
      const Reduction vs_ppf = AccelerationReduction(
          m, FindPaperCase(cases, ControllerKind::kBacksteppingPpf, c.fault)->report.windows[i]);
      const Reduction vs_passive = AccelerationReduction(
          m, FindPaperCase(cases, ControllerKind::kPassive, c.fault)->report.windows[i]);
      const bool proposed =
          c.controller == ControllerKind::kAfppf || c.controller == ControllerKind::kAfppfPrinted;
      fmt::format_to(out, "| {} | {} | {:.1f} | {:.1f} | {:.1f} | {:.1f} | {} |\n",
                     ControllerName(c.controller), Fault(c.fault), vs_ppf.heave_percent,
                     vs_ppf.pitch_percent, vs_passive.heave_percent, vs_passive.pitch_percent,
                     proposed ? fmt::format("{} (vs back-ppf)", kPaperClaimedReductionPercent)
                              : std::string("-"));
    }
    fmt::format_to(out,
                   "\nRide comfort, ISO 2631-1 (filters from t = 0; We has no multiplying "
                   "factor applied):\n\n| controller | fault | Wk RMS z_s'' (m/s^2) | VDV "
                   "(m/s^1.75) | We RMS psi'' (rad/s^2) |\n|---|---|---:|---:|---:|\n");
    for (const PaperCase& c : cases) {
      const WindowMetrics& m = c.report.windows[i];
      fmt::format_to(out, "| {} | {} | {:.3e} | {:.3e} | {:.3e} |\n", ControllerName(c.controller),
                     Fault(c.fault), m.wk_rms_zs_ddot_m_per_s2, m.vdv_zs_ddot_m_per_s175,
                     m.we_rms_pitch_ddot_rad_per_s2);
    }
    fmt::format_to(out, "\n");
  }
  fmt::format_to(out,
                 "## Prescribed-performance envelope\n\n"
                 "Exits of |e| >= beta delta(t), located at output-sample resolution.\n\n"
                 "| controller | fault | episodes | heave outside (s) | pitch outside (s) | "
                 "worst |e|/bound | first exit (s) | status | wall time (ms) |\n"
                 "|---|---|---:|---:|---:|---:|---:|---|---:|\n");
  for (const PaperCase& c : cases) {
    const double dt = scenario.simulation.log_period_s;
    fmt::format_to(out, "| {} | {} | {} | {:.3f} | {:.3f} | {:.3f} | {} | {} | {:.1f} |\n",
                   ControllerName(c.controller), Fault(c.fault), c.report.envelope_exits.size(),
                   ExitSeconds(c.report, "heave", dt), ExitSeconds(c.report, "pitch", dt),
                   WorstRatio(c.report),
                   c.report.envelope_exits.empty()
                       ? std::string("-")
                       : fmt::format("{:.3f}", c.report.envelope_exits.front().start_s),
                   TerminationName(c.result.status.reason), 1e3 * c.report.wall_time_s);
  }
  return fmt::to_string(b);
}

std::string PaperSummaryJson(const std::vector<PaperCase>& cases, const Scenario& scenario,
                             PaperRunFiles files) {
  nlohmann::ordered_json j;
  j["scenario"] = scenario.name;
  j["paper_claimed_reduction_percent"] = kPaperClaimedReductionPercent;
  j["provenance"] = scenario.provenance;
  auto& runs = j["runs"];
  runs = nlohmann::ordered_json::array();
  for (const PaperCase& c : cases) {
    nlohmann::ordered_json r = nlohmann::ordered_json::parse(RunSummaryJson(c.report));
    r.erase("provenance");  // once, at the top level
    auto& reductions = r["acceleration_reduction_percent"];
    reductions = nlohmann::ordered_json::array();
    const PaperCase* ppf = FindPaperCase(cases, ControllerKind::kBacksteppingPpf, c.fault);
    const PaperCase* passive = FindPaperCase(cases, ControllerKind::kPassive, c.fault);
    for (std::size_t i = 0; i < c.report.windows.size(); ++i) {
      const Reduction a = AccelerationReduction(c.report.windows[i], ppf->report.windows[i]);
      const Reduction p = AccelerationReduction(c.report.windows[i], passive->report.windows[i]);
      reductions.push_back({{"window", c.report.windows[i].window.name},
                            {"heave_vs_back_ppf", a.heave_percent},
                            {"pitch_vs_back_ppf", a.pitch_percent},
                            {"heave_vs_passive", p.heave_percent},
                            {"pitch_vs_passive", p.pitch_percent}});
    }
    if (files.csv) r["run_csv"] = fmt::format("runs/{}.csv", PaperCaseStem(c));
    if (files.hdf5) r["run_hdf5"] = fmt::format("runs/{}.h5", PaperCaseStem(c));
    runs.push_back(std::move(r));
  }
  return j.dump(2) + "\n";
}

}  // namespace suspsim
