// The HTML report of a study.

#include "suspsim/sweep/sweep_html.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string_view>

#include <fmt/format.h>

namespace suspsim::sweep {
namespace {

// The metrics drawn as box plots, per window (larger is worse for each).
constexpr std::string_view kBoxMetrics[] = {"rms_zs_ddot_m_per_s2", "rms_pitch_ddot_rad_per_s2",
                                            "wk_rms_zs_ddot_m_per_s2"};
constexpr std::string_view kOk = "reached_end";
constexpr std::size_t kMaxListedFailures = 100;

std::string CaseLabel(std::string_view controller, std::string_view fault) {
  return fmt::format("{}/fault-{}", controller, fault);
}

// Letters, digits, '_' and '-' only: a metric name as part of an id.
std::string IdPart(std::string_view text) {
  std::string id;
  for (const char c : text) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '-';
    id += keep ? c : '_';
  }
  return id;
}

double Number(const std::string& field) { return WholeFieldNumber(field).value_or(std::nan("")); }

HtmlTable SummaryTable(const Study& study, const std::vector<CaseSummary>& cases) {
  HtmlTable t;
  t.id = "summary";
  t.title = "Summary per case";
  t.note = fmt::format(
      "Shares of all runs of the case; statistics over the runs that reached their end. "
      "p50 and p95 of the RMS heave acceleration per window (m/s²); every other metric is in "
      "summary.json.");
  t.columns = {"controller",        "fault",   "runs",   "reached end", "failed", "invalid",
               "left the envelope", "RSD > 1", "RTF > 1"};
  for (const TimeWindow& w : study.base.metric_windows) {
    t.columns.push_back(fmt::format("p50 rms_zs_ddot@{}", w.name));
    t.columns.push_back(fmt::format("p95 rms_zs_ddot@{}", w.name));
  }
  for (const CaseSummary& c : cases) {
    std::vector<HtmlCell> row{c.controller,
                              c.fault,
                              static_cast<double>(c.runs),
                              static_cast<double>(c.ok),
                              static_cast<double>(c.failed),
                              static_cast<double>(c.invalid),
                              c.Share(c.envelope_exit),
                              c.Share(c.rsd_exceeded),
                              c.Share(c.rtf_exceeded)};
    for (const TimeWindow& w : study.base.metric_windows) {
      const std::string name = fmt::format("rms_zs_ddot_m_per_s2@{}", w.name);
      const auto it = std::find_if(c.metrics.begin(), c.metrics.end(),
                                   [&name](const auto& m) { return m.first == name; });
      row.emplace_back(it == c.metrics.end() ? std::nan("") : it->second.p50);
      row.emplace_back(it == c.metrics.end() ? std::nan("") : it->second.p95);
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

HtmlBoxPlotGroup Distributions(const Study& study, const RunsTable& table,
                               const std::vector<CaseSummary>& cases) {
  HtmlBoxPlotGroup g;
  g.id = "distributions";
  g.title = "Distributions over the draws";
  g.note =
      "One box per controller and fault case: the quartiles, the median (red), whiskers to the "
      "last run within 1.5 interquartile ranges, and beyond them each run as a circle. Runs "
      "that did not reach their end are left out (they are listed below). Hover a box for its "
      "numbers.";
  const std::size_t controller = table.Column("controller");
  const std::size_t fault = table.Column("fault");
  const std::size_t status = table.Column("status");
  auto chart = [&](const std::string& column, const std::string& title) {
    HtmlBoxPlot plot;
    plot.id = "box-" + IdPart(column);
    plot.title = title;
    plot.y_label = column;
    const std::size_t k = table.Column(column);
    for (const CaseSummary& c : cases) {
      std::vector<double> values;
      for (const auto& row : table.rows) {
        if (row[controller] == c.controller && row[fault] == c.fault && row[status] == kOk) {
          values.push_back(Number(row[k]));
        }
      }
      plot.groups.emplace_back(CaseLabel(c.controller, c.fault), std::move(values));
    }
    g.charts.push_back(std::move(plot));
  };
  for (const TimeWindow& w : study.base.metric_windows) {
    for (const std::string_view m : kBoxMetrics) {
      const std::string column = fmt::format("{}@{}", m, w.name);
      if (table.HasColumn(column)) chart(column, fmt::format("{}, window {}", m, w.name));
    }
  }
  if (table.HasColumn("envelope_worst_ratio")) {
    chart("envelope_worst_ratio", "Worst |e| / bound of the envelope (exits when > 1)");
  }
  return g;
}

// The runs that failed or were invalid, then per case the run with the largest RMS heave
// acceleration in the last window: the draws to look at first.
HtmlTable WorstRuns(const Study& study, const RunsTable& table,
                    const std::vector<CaseSummary>& cases) {
  HtmlTable t;
  t.id = "worst-runs";
  t.title = "Failed runs and the worst run of each case";
  const std::string metric =
      study.base.metric_windows.empty()
          ? std::string()
          : fmt::format("rms_zs_ddot_m_per_s2@{}", study.base.metric_windows.back().name);
  std::vector<std::string> columns = {"run",    "draw",    "controller", "fault",
                                      "status", "t_end_s", "cause"};
  for (const std::string& key : study.VariedKeys()) columns.push_back(key);
  if (!metric.empty() && table.HasColumn(metric)) columns.push_back(metric);
  std::vector<std::size_t> index;
  index.reserve(columns.size());
  for (const std::string& c : columns) index.push_back(table.Column(c));
  t.columns = columns;
  t.columns.insert(t.columns.begin(), "why listed");
  auto add = [&](const std::vector<std::string>& row, const std::string& why) {
    std::vector<HtmlCell> cells{why};
    for (const std::size_t k : index) {
      const double v = Number(row[k]);
      cells.emplace_back(std::isnan(v) ? HtmlCell(row[k]) : HtmlCell(v));
    }
    t.rows.push_back(std::move(cells));
  };
  const std::size_t status = table.Column("status");
  std::size_t failures = 0;
  for (const auto& row : table.rows) {
    if (row[status] != kOk && failures++ < kMaxListedFailures) add(row, "did not reach the end");
  }
  if (failures > kMaxListedFailures) {
    t.note = fmt::format(
        "{} runs did not reach their end; the first {} are listed (all are in "
        "runs.csv).",
        failures, kMaxListedFailures);
  }
  if (metric.empty() || !table.HasColumn(metric)) return t;
  const std::size_t k = table.Column(metric);
  const std::size_t controller = table.Column("controller");
  const std::size_t fault = table.Column("fault");
  for (const CaseSummary& c : cases) {
    const std::vector<std::string>* worst = nullptr;
    for (const auto& row : table.rows) {
      if (row[controller] != c.controller || row[fault] != c.fault || row[status] != kOk) continue;
      if (worst == nullptr || Number(row[k]) > Number((*worst)[k])) worst = &row;
    }
    if (worst != nullptr) add(*worst, "the case's largest " + metric);
  }
  return t;
}

}  // namespace

HtmlReport SweepHtmlReport(const Study& study, const RunsTable& table,
                           const std::vector<CaseSummary>& cases,
                           const std::string& scenario_toml) {
  HtmlReport report;
  report.title = fmt::format("suspsim sweep: {}", study.name);
  report.subtitle = study.description;
  report.sections.emplace_back(SummaryTable(study, cases));
  report.sections.emplace_back(Distributions(study, table, cases));
  report.sections.emplace_back(WorstRuns(study, table, cases));
  report.sections.emplace_back(HtmlText{"study", "The study file", study.text, true});
  report.sections.emplace_back(
      HtmlText{"scenario", "The base scenario (resolved TOML)", scenario_toml, true});
  return report;
}

}  // namespace suspsim::sweep
