// The HTML report of `suspsim paper`: the claims measured, the tables, figures 3-11.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

#include "suspsim/io/scenario_io.h"
#include "suspsim/report/html_reports.h"
#include "suspsim/report/html_time_series.h"

namespace suspsim {
namespace {

// The window [start, end], or the longest one when the scenario has no such window.
std::size_t WindowIndex(const PaperCase& c, double start_s, double end_s) {
  const auto& w = c.report.windows;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (w[i].window.start_s == start_s && w[i].window.end_s == end_s) return i;
  }
  std::size_t longest = 0;
  for (std::size_t i = 1; i < w.size(); ++i) {
    if (w[i].window.end_s - w[i].window.start_s >
        w[longest].window.end_s - w[longest].window.start_s) {
      longest = i;
    }
  }
  return longest;
}

std::string Verdict(bool holds) { return holds ? "holds" : "does not hold"; }

using Row = std::vector<HtmlCell>;

// Claim 1: "the RMS acceleration value is decreased by 68.1 %" against Back-PPF (with the
// fault, in the steady faulty window 5.5-10 s).
void ReductionClaims(const std::vector<PaperCase>& cases, std::vector<Row>& rows) {
  const PaperCase* ppf = FindPaperCase(cases, ControllerKind::kBacksteppingPpf, true);
  if (ppf == nullptr) return;
  for (ControllerKind kind :
       {ControllerKind::kAfppf, ControllerKind::kAfppfPrinted, ControllerKind::kAfppfFtc}) {
    const PaperCase* c = FindPaperCase(cases, kind, true);
    if (c == nullptr) continue;
    const std::size_t w = WindowIndex(*c, 5.5, 10.0);
    const Reduction r = AccelerationReduction(c->report.windows[w], ppf->report.windows[w]);
    const bool holds = r.heave_percent >= kPaperClaimedReductionPercent &&
                       r.pitch_percent >= kPaperClaimedReductionPercent;
    rows.push_back(
        {std::string("RMS acceleration reduced by 68.1 % against Back-PPF"),
         std::string(ControllerName(kind)), Verdict(holds),
         fmt::format("fault on, {}: heave {:+.1f} %, pitch {:+.1f} % (positive = "
                     "reduction)",
                     c->report.windows[w].window.name, r.heave_percent, r.pitch_percent)});
  }
}

// Claim 2: both motions stay inside the prescribed bounds.
void EnvelopeClaims(const std::vector<PaperCase>& cases, std::vector<Row>& rows) {
  for (ControllerKind kind :
       {ControllerKind::kAfppf, ControllerKind::kAfppfPrinted, ControllerKind::kAfppfFtc}) {
    const PaperCase* off = FindPaperCase(cases, kind, false);
    const PaperCase* on = FindPaperCase(cases, kind, true);
    if (off == nullptr || on == nullptr) continue;
    const std::size_t n_off = off->report.envelope_exits.size();
    const std::size_t n_on = on->report.envelope_exits.size();
    rows.push_back({std::string("heave and pitch stay inside the prescribed bounds"),
                    std::string(ControllerName(kind)), Verdict(n_off == 0 && n_on == 0),
                    fmt::format("exit episodes: {} without the fault, {} with it", n_off, n_on)});
  }
}

// Claims 3 and 4: |RSD| < 1 and RTF < 1 over the whole run, for the proposed law.
void SafetyClaims(const std::vector<PaperCase>& cases, std::vector<Row>& rows) {
  for (ControllerKind kind : {ControllerKind::kAfppf, ControllerKind::kAfppfPrinted}) {
    double rsd = 0.0, rtf_sum = 0.0, rtf_wheel = 0.0;
    bool found = false;
    for (bool fault : {false, true}) {
      const PaperCase* c = FindPaperCase(cases, kind, fault);
      if (c == nullptr) continue;
      found = true;
      const WindowMetrics& m = c->report.windows[WindowIndex(*c, 0.0, 15.0)];
      rsd = std::max({rsd, m.peak_abs_rsd_front, m.peak_abs_rsd_rear});
      rtf_sum = std::max(rtf_sum, m.peak_abs_rtf_sum);
      rtf_wheel = std::max({rtf_wheel, m.peak_abs_rtf_front, m.peak_abs_rtf_rear});
    }
    if (!found) continue;
    const std::string name(ControllerName(kind));
    rows.push_back({std::string("relative suspension deflection below 1"), name, Verdict(rsd < 1),
                    fmt::format("peak |RSD| {:.3f} (both axles, both fault cases)", rsd)});
    rows.push_back({std::string("relative tire force below 1, eq. (13)"), name,
                    Verdict(rtf_sum < 1), fmt::format("peak |RTF| {:.3f}", rtf_sum)});
    rows.push_back(
        {std::string("relative tire force below 1, per wheel"), name, Verdict(rtf_wheel < 1),
         fmt::format("peak per-wheel |RTF| {:.3f} (static wheel load as reference)", rtf_wheel)});
  }
}

// Claim 7: the proposed law needs a smaller control signal than Back-PPF and backstepping.
void EffortClaims(const std::vector<PaperCase>& cases, std::vector<Row>& rows) {
  for (ControllerKind kind : {ControllerKind::kAfppf, ControllerKind::kAfppfPrinted}) {
    bool holds = true, found = false;
    std::string measured;
    for (bool fault : {false, true}) {
      const PaperCase* c = FindPaperCase(cases, kind, fault);
      if (c == nullptr) continue;
      const std::size_t w = WindowIndex(*c, 0.0, 15.0);
      const WindowMetrics& m = c->report.windows[w];
      for (ControllerKind other :
           {ControllerKind::kBacksteppingPpf, ControllerKind::kBackstepping}) {
        const PaperCase* o = FindPaperCase(cases, other, fault);
        if (o == nullptr) continue;
        found = true;
        const WindowMetrics& n = o->report.windows[w];
        holds = holds && m.rms_heave_force_N < n.rms_heave_force_N &&
                m.rms_pitch_moment_Nm < n.rms_pitch_moment_Nm;
      }
      fmt::format_to(std::back_inserter(measured), "{}fault {}: RMS F_v {:.4g} N, F_ψ {:.4g} N m",
                     measured.empty() ? "" : "; ", fault ? "on" : "off", m.rms_heave_force_N,
                     m.rms_pitch_moment_Nm);
    }
    if (!found) continue;
    rows.push_back({std::string("smaller control signal than Back-PPF and backstepping"),
                    std::string(ControllerName(kind)), Verdict(holds),
                    measured + " (0-15 s; compare the table of metrics)"});
  }
}

HtmlTable ClaimsTable(const std::vector<PaperCase>& cases) {
  HtmlTable t;
  t.id = "claims";
  t.title = "The paper's claims, measured";
  t.note =
      "Each verdict is computed from this run's metrics; docs/reproduction.md discusses every "
      "claim of the paper, with the readings that do not reduce to one number.";
  t.columns = {"claim", "controller", "verdict", "measurement"};
  t.verdict_column = 2;
  ReductionClaims(cases, t.rows);
  EnvelopeClaims(cases, t.rows);
  SafetyClaims(cases, t.rows);
  EffortClaims(cases, t.rows);
  return t;
}

HtmlTable ExitsTable(const std::vector<PaperCase>& cases) {
  HtmlTable t;
  t.id = "exits";
  t.title = "Prescribed-performance envelope and run status";
  t.note = "Exits of |e| >= β δ(t), located at output-sample resolution.";
  t.columns = {"controller",     "fault",  "exit episodes", "worst |e|/bound",
               "first exit (s)", "status", "ended at (s)",  "wall time (ms)"};
  for (const PaperCase& c : cases) {
    double worst = 0.0;
    for (const EnvelopeEpisode& e : c.report.envelope_exits) worst = std::max(worst, e.worst_ratio);
    const double nan = std::nan("");
    t.rows.push_back(
        {std::string(ControllerName(c.controller)), std::string(c.fault ? "on" : "off"),
         static_cast<double>(c.report.envelope_exits.size()), worst,
         c.report.envelope_exits.empty() ? nan : c.report.envelope_exits.front().start_s,
         std::string(TerminationName(c.result.status.reason)), c.result.status.t_s,
         1e3 * c.report.wall_time_s});
  }
  return t;
}

}  // namespace

HtmlReport PaperHtmlReport(const std::vector<PaperCase>& cases, const Scenario& scenario,
                           const std::string& chain) {
  HtmlReport report;
  report.title = chain.empty() ? fmt::format("suspsim paper: {}", scenario.name)
                               : fmt::format("suspsim paper: {} ({} chain)", scenario.name, chain);
  report.subtitle =
      "Adaptive fuzzy observer control for a half-car active suspension with prescribed "
      "performance and actuator fault: every controller with the fault off and on.";
  report.sections.emplace_back(ClaimsTable(cases));
  report.sections.emplace_back(HtmlTableFromCsv(
      "metrics", "Metrics per controller, fault case and window", PaperSummaryCsv(cases)));
  report.sections.emplace_back(ExitsTable(cases));

  std::vector<HtmlRun> runs;
  runs.reserve(cases.size());
  for (const PaperCase& c : cases) {
    runs.push_back({std::string(ControllerName(c.controller)), c.fault, &c.result.trajectory,
                    scenario.heave_envelope, scenario.pitch_envelope, c.report.envelope_exits});
  }
  HtmlTimeSeriesOptions options;
  for (const auto& f : scenario.faults.heave)
    options.fault_windows_s.emplace_back(f.start_s, f.end_s);
  for (HtmlFigureGroup& g : PaperTimeSeries(runs, options))
    report.sections.emplace_back(std::move(g));

  report.sections.emplace_back(
      HtmlText{"scenario", "The scenario (resolved TOML)", SaveScenarioToString(scenario), true});
  report.sections.emplace_back(ProvenanceTable("provenance", scenario));
  return report;
}

}  // namespace suspsim
