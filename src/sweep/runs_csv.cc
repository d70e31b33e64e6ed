/// @file sweep/runs_csv.cc
/// Writing, reading, resuming and sorting runs.csv.

#include "suspsim/sweep/runs_csv.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "suspsim/io/run_case.h"

namespace suspsim::sweep {
namespace {

constexpr std::string_view kFixedColumns[] = {"run",    "draw",    "controller", "fault",
                                              "status", "t_end_s", "cause"};

std::string Number(double x) { return fmt::format("{}", x); }

std::string Value(const ScenarioValue& v) {
  if (const double* x = std::get_if<double>(&v)) return Number(*x);
  return CsvField(std::get<std::string>(v));
}

long ParseRun(const std::string& field) {
  long run = -1;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), run);
  if (ec != std::errc{} || end != field.data() + field.size()) return -1;
  return run;
}

std::string Serialize(const std::vector<std::string>& row) {
  std::string line;
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (i > 0) line += ',';
    line += CsvField(row[i]);
  }
  line += '\n';
  return line;
}

/// ",v1,v2,..." of `window` in the order of `names`, empty where it has no such metric.
std::string ModelWindowFields(const std::vector<std::string>& names,
                              const ModelWindowMetrics& window) {
  std::string out;
  std::size_t next = 0;  // the values come in the names' order unless the columns differ
  for (const std::string& name : names) {
    out += ',';
    const auto& values = window.values;
    if (next < values.size() && values[next].first == name) {
      out += Number(values[next++].second);
      continue;
    }
    const auto it =
        std::find_if(values.begin(), values.end(), [&](const auto& v) { return v.first == name; });
    if (it != values.end()) {
      out += Number(it->second);
      next = static_cast<std::size_t>(it - values.begin()) + 1;
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> RunsCsvColumns(const Study& study) {
  std::vector<std::string> columns(std::begin(kFixedColumns), std::end(kFixedColumns));
  for (const std::string& key : study.VariedKeys()) columns.push_back(key);
  const std::vector<std::string> metrics = WindowMetricNames(study.base);
  for (const TimeWindow& w : study.base.metric_windows) {
    for (const std::string& name : metrics) columns.push_back(fmt::format("{}@{}", name, w.name));
  }
  for (std::string_view c : kEnvelopeColumns) columns.emplace_back(c);
  return columns;
}

std::string RunsCsvHeader(const Study& study) { return Serialize(RunsCsvColumns(study)); }

std::string CsvField(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (const char ch : text) {
    if (ch == '"') out += '"';
    out += ch;
  }
  out += '"';
  return out;
}

std::string RunsCsvRows(const Study& study, const RunResult& result) {
  const std::size_t num_windows = study.base.metric_windows.size();
  const std::vector<std::string> names = WindowMetricNames(study.base);
  const std::size_t num_metrics = names.size();
  std::string out;
  for (const CaseResult& c : result.cases) {
    out +=
        fmt::format("{},{},{},{},{},", result.point.run, result.point.draw,
                    CaseControllerName(c.study_case), c.study_case.fault ? "on" : "off", c.status);
    out += c.has_report ? Number(c.t_end_s) : std::string();
    out += ',';
    out += CsvField(c.cause);
    for (const auto& [key, value] : result.point.values) out += ',' + Value(value);
    for (std::size_t w = 0; w < num_windows; ++w) {
      if (c.has_report && w < c.report.windows.size()) {
        for (const auto& [name, value] : MetricFields(c.report.windows[w])) {
          out += ',' + Number(value);
        }
      } else if (c.has_report && w < c.report.model_windows.size()) {
        // by name: a draw that changes the model's columns (its physics) leaves a metric of
        // the header empty, and one the header lacks out
        out += ModelWindowFields(names, c.report.model_windows[w]);
      } else {
        out += std::string(num_metrics, ',');
      }
    }
    if (c.has_report) {
      out += fmt::format(",{},{},{},{}", c.report.envelope_exits.size(),
                         Number(c.envelope_exit_heave_s), Number(c.envelope_exit_pitch_s),
                         Number(c.envelope_worst_ratio));
    } else {
      out += ",,,,";
    }
    out += '\n';
  }
  return out;
}

std::size_t RunsTable::Column(std::string_view name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw std::out_of_range(fmt::format("runs.csv: no column {}", name));
  return static_cast<std::size_t>(it - columns.begin());
}

bool RunsTable::HasColumn(std::string_view name) const {
  return std::find(columns.begin(), columns.end(), name) != columns.end();
}

RunsTable ParseRunsCsv(std::string_view text, long* dropped) {
  // Records (RFC 4180: quoted fields may hold commas, quotes and line breaks); a record is
  // complete only when its line break is there.
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false;
  bool field_started = false;
  long torn = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (quoted) {
      if (ch == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        field += ch;
      }
      continue;
    }
    if (ch == '"' && !field_started) {
      quoted = true;
      field_started = true;
    } else if (ch == ',') {
      record.push_back(std::move(field));
      field.clear();
      field_started = false;
    } else if (ch == '\n') {
      if (!field.empty() && field.back() == '\r') field.pop_back();
      record.push_back(std::move(field));
      field.clear();
      field_started = false;
      records.push_back(std::move(record));
      record.clear();
    } else {
      field += ch;
      field_started = true;
    }
  }
  if (field_started || !record.empty() || quoted) ++torn;  // a last line without its '\n'

  RunsTable table;
  if (!records.empty()) {
    table.columns = std::move(records.front());
    for (std::size_t r = 1; r < records.size(); ++r) {
      if (records[r].size() == table.columns.size()) {
        table.rows.push_back(std::move(records[r]));
      } else {
        ++torn;
      }
    }
  }
  if (dropped != nullptr) *dropped = torn;
  return table;
}

ResumeState ReadForResume(const Study& study, std::string_view text) {
  ResumeState state;
  RunsTable table = ParseRunsCsv(text, &state.dropped_rows);
  const std::vector<std::string> expected = RunsCsvColumns(study);
  if (table.columns != expected) {
    throw std::runtime_error(
        "runs.csv: its columns are not this study's (another study, other varied keys or "
        "metric windows); allowed: resume the study that wrote it, or choose another --out");
  }
  const std::size_t run_col = table.Column("run");
  const std::size_t controller_col = table.Column("controller");
  const std::size_t fault_col = table.Column("fault");
  // A run is done when every case has exactly one row.
  std::map<long, std::vector<std::string>> cases_of;
  for (const auto& row : table.rows) {
    const long run = ParseRun(row[run_col]);
    if (run < 0) continue;
    cases_of[run].push_back(row[controller_col] + "/fault-" + row[fault_col]);
  }
  std::vector<std::string> wanted;
  for (const StudyCase& c : study.cases) wanted.push_back(CaseName(c));
  std::sort(wanted.begin(), wanted.end());
  for (auto& [run, names] : cases_of) {
    std::sort(names.begin(), names.end());
    if (names == wanted) state.done_runs.insert(run);
  }
  state.kept_text = Serialize(table.columns);
  for (const auto& row : table.rows) {
    const long run = ParseRun(row[run_col]);
    if (state.done_runs.contains(run)) {
      state.kept_text += Serialize(row);
    } else {
      ++state.dropped_rows;
    }
  }
  return state;
}

std::string SortRunsCsv(std::string_view text) {
  RunsTable table = ParseRunsCsv(text);
  if (table.columns.empty()) return std::string(text);
  const std::size_t run_col = table.Column("run");
  std::stable_sort(table.rows.begin(), table.rows.end(), [run_col](const auto& a, const auto& b) {
    return ParseRun(a[run_col]) < ParseRun(b[run_col]);
  });
  std::string out = Serialize(table.columns);
  for (const auto& row : table.rows) out += Serialize(row);
  return out;
}

}  // namespace suspsim::sweep
