// The HTML report of `suspsim run`, and the tables every report shares.

#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

#include "suspsim/io/scenario_io.h"
#include "suspsim/report/html_reports.h"
#include "suspsim/report/html_time_series.h"

namespace suspsim {
namespace {

// One CSV record (RFC 4180: fields in double quotes may hold commas, quotes doubled).
std::vector<std::string> CsvFields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

HtmlCell CellOf(const std::string& field) {
  if (const std::optional<double> v = WholeFieldNumber(field)) return *v;
  return field;
}

HtmlTable WindowTable(const RunReport& report) {
  HtmlTable t;
  t.id = "metrics";
  t.title = "Metrics per window";
  t.columns = {"window", "start (s)", "end (s)"};
  if (!report.windows.empty()) {
    VisitMetricFields(report.windows.front(),
                      [&t](const char* name, const double&) { t.columns.emplace_back(name); });
  }
  for (const WindowMetrics& m : report.windows) {
    std::vector<HtmlCell> row{m.window.name, m.window.start_s, m.window.end_s};
    VisitMetricFields(m, [&row](const char*, const double& v) { row.emplace_back(v); });
    t.rows.push_back(std::move(row));
  }
  return t;
}

HtmlTable StatusTable(const SimulationStatus& status, const RunReport& report) {
  HtmlTable t;
  t.id = "status";
  t.title = "The run";
  t.columns = {"scenario",     "controller", "fault",         "status",
               "ended at (s)", "message",    "exit episodes", "wall time (ms)"};
  t.rows.push_back({report.scenario, report.controller,
                    std::string(report.fault_enabled ? "on" : "off"),
                    std::string(TerminationName(status.reason)), status.t_s, status.message,
                    static_cast<double>(report.envelope_exits.size()), 1e3 * report.wall_time_s});
  return t;
}

HtmlTable EpisodesTable(const RunReport& report) {
  HtmlTable t;
  t.id = "exits";
  t.title = "Envelope exits";
  t.note = report.envelope_exits.empty() ? "The run never leaves the envelope." : "";
  t.columns = {"channel", "start (s)", "end (s)", "worst |e| - bound", "worst |e|/bound"};
  for (const EnvelopeEpisode& e : report.envelope_exits) {
    t.rows.push_back({e.channel, e.start_s, e.end_s, e.worst_excess, e.worst_ratio});
  }
  return t;
}

}  // namespace

HtmlTable HtmlTableFromCsv(std::string id, std::string title, const std::string& csv) {
  HtmlTable t;
  t.id = std::move(id);
  t.title = std::move(title);
  std::size_t start = 0;
  while (start < csv.size()) {
    std::size_t end = csv.find('\n', start);
    if (end == std::string::npos) end = csv.size();
    const std::string line = csv.substr(start, end - start);
    start = end + 1;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields = CsvFields(line);
    if (t.columns.empty()) {
      t.columns = std::move(fields);
      continue;
    }
    if (fields.size() != t.columns.size()) {
      throw std::invalid_argument(
          fmt::format("html report: table '{}': a CSV row of {} fields "
                      "for {} columns",
                      t.id, fields.size(), t.columns.size()));
    }
    std::vector<HtmlCell> row;
    row.reserve(fields.size());
    for (const std::string& f : fields) row.push_back(CellOf(f));
    t.rows.push_back(std::move(row));
  }
  return t;
}

HtmlTable ProvenanceTable(std::string id, const Scenario& scenario) {
  HtmlTable t;
  t.id = std::move(id);
  t.title = "Where each value comes from";
  t.note =
      "paper: printed in the paper; assumed: fixed where the paper is silent (docs/model.md); "
      "measured: from a data sheet or a measurement; other entries as the scenario file says.";
  t.columns = {"key", "source"};
  for (const auto& [key, source] : scenario.provenance) t.rows.push_back({key, source});
  return t;
}

HtmlReport RunHtmlReport(const Trajectory& trajectory, const SimulationStatus& status,
                         const RunReport& report, const Scenario& scenario) {
  HtmlReport html;
  html.title = fmt::format("suspsim run: {}, {}", scenario.name, report.controller);
  html.subtitle = scenario.description;
  html.sections.emplace_back(StatusTable(status, report));
  html.sections.emplace_back(WindowTable(report));
  html.sections.emplace_back(EpisodesTable(report));
  std::vector<HtmlRun> runs{{report.controller, report.fault_enabled, &trajectory,
                             scenario.heave_envelope, scenario.pitch_envelope,
                             report.envelope_exits}};
  HtmlTimeSeriesOptions options;
  if (report.fault_enabled) {
    for (const auto& f : scenario.faults.heave)
      options.fault_windows_s.emplace_back(f.start_s, f.end_s);
  }
  if (!trajectory.samples.empty()) {
    for (HtmlFigureGroup& g : PaperTimeSeries(runs, options))
      html.sections.emplace_back(std::move(g));
  }
  html.sections.emplace_back(HtmlText{
      "scenario", "The scenario (resolved TOML)",
      report.scenario_toml.empty() ? SaveScenarioToString(scenario) : report.scenario_toml, true});
  html.sections.emplace_back(ProvenanceTable("provenance", scenario));
  return html;
}

}  // namespace suspsim
