/// @file sweep/summary.cc
/// Per-case statistics of runs.csv and the summary.md / summary.json of a study.

#include "suspsim/sweep/summary.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "suspsim/sweep/engine.h"

namespace suspsim::sweep {
namespace {

double Parse(const std::string& field) {
  if (field.empty()) return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  const double x = std::strtod(field.c_str(), &end);
  return end == field.c_str() + field.size() ? x : std::numeric_limits<double>::quiet_NaN();
}

bool IsMetricColumn(std::string_view name) {
  if (name.find('@') != std::string_view::npos) return true;
  for (std::string_view c : kEnvelopeColumns) {
    if (c == name) return true;
  }
  return false;
}

std::string VariableText(const Variable& v) {
  auto list = [&]() {
    std::string out;
    for (const ScenarioValue& x : v.values) {
      if (!out.empty()) out += ", ";
      if (const double* d = std::get_if<double>(&x)) {
        out += fmt::format("{}", *d);
      } else {
        out += std::get<std::string>(x);
      }
    }
    return out;
  };
  std::string what;
  switch (v.distribution) {
    case Distribution::kGrid: what = fmt::format("grid [{}]", list()); break;
    case Distribution::kChoice: what = fmt::format("choice of [{}]", list()); break;
    case Distribution::kUniform: what = fmt::format("uniform [{}, {})", v.min, v.max); break;
    case Distribution::kUniformInteger:
      what = fmt::format("uniform integer [{}, {}]", v.min, v.max);
      break;
    case Distribution::kNormal: what = fmt::format("normal({}, {})", v.mean, v.std_dev); break;
    case Distribution::kTruncatedNormal:
      what = fmt::format("normal({}, {}) truncated to [{}, {}]", v.mean, v.std_dev, v.min, v.max);
      break;
  }
  const char* apply = v.apply == Apply::kSet   ? ""
                      : v.apply == Apply::kAdd ? ", added to the base value"
                                               : ", times the base value";
  return fmt::format("{}{}", what, apply);
}

std::string Keys(const Variable& v) {
  std::string out;
  for (const std::string& k : v.keys) out += (out.empty() ? "`" : ", `") + k + "`";
  return out;
}

std::string Percent(long n, long of) {
  return of > 0 ? fmt::format("{:.1f} %", 100.0 * static_cast<double>(n) / static_cast<double>(of))
                : "-";
}

}  // namespace

std::vector<CaseSummary> SummarizeRuns(const RunsTable& table) {
  const std::size_t run_col = table.Column("run");
  const std::size_t controller_col = table.Column("controller");
  const std::size_t fault_col = table.Column("fault");
  const std::size_t status_col = table.Column("status");
  std::vector<std::size_t> metric_cols, rsd_cols, rtf_cols;
  for (std::size_t i = 0; i < table.columns.size(); ++i) {
    const std::string& name = table.columns[i];
    if (!IsMetricColumn(name)) continue;
    metric_cols.push_back(i);
    // the half car's peak_abs_rsd_front, the quarter car's peak_rsd, the full car's peak_rsd_fl
    if (name.starts_with("peak_abs_rsd_front@") || name.starts_with("peak_abs_rsd_rear@") ||
        name.starts_with("peak_rsd@") || name.starts_with("peak_rsd_")) {
      rsd_cols.push_back(i);
    }
    if (name.starts_with("peak_abs_rtf_front@") || name.starts_with("peak_abs_rtf_rear@") ||
        name.starts_with("peak_rtf@") || name.starts_with("peak_rtf_")) {
      rtf_cols.push_back(i);
    }
  }
  const std::size_t exits_col = table.Column("envelope_exits");

  std::vector<std::string> order;
  std::map<std::string, std::vector<const std::vector<std::string>*>> rows_of;
  for (const auto& row : table.rows) {
    const std::string name = row[controller_col] + "/" + row[fault_col];
    auto [it, inserted] = rows_of.try_emplace(name);
    if (inserted) order.push_back(name);
    it->second.push_back(&row);
  }

  std::vector<CaseSummary> out;
  for (const std::string& name : order) {
    const auto& rows = rows_of[name];
    CaseSummary s;
    s.controller = (*rows.front())[controller_col];
    s.fault = (*rows.front())[fault_col];
    s.runs = static_cast<long>(rows.size());
    std::vector<const std::vector<std::string>*> ok_rows;
    for (const auto* row : rows) {
      const std::string& status = (*row)[status_col];
      if (status == kStatusInvalid) {
        ++s.invalid;
        continue;
      }
      if (status == TerminationName(Termination::kReachedEnd)) {
        ++s.ok;
        ok_rows.push_back(row);
      } else {
        ++s.failed;
      }
      if (Parse((*row)[exits_col]) > 0.0) ++s.envelope_exit;
      auto exceeds = [&](const std::vector<std::size_t>& cols) {
        for (std::size_t c : cols) {
          if (Parse((*row)[c]) > 1.0) return true;
        }
        return false;
      };
      if (exceeds(rsd_cols)) ++s.rsd_exceeded;
      if (exceeds(rtf_cols)) ++s.rtf_exceeded;
    }
    std::vector<long> runs;
    runs.reserve(ok_rows.size());
    for (const auto* row : ok_rows) runs.push_back(std::atol((*row)[run_col].c_str()));
    for (std::size_t c : metric_cols) {
      std::vector<double> values;
      values.reserve(ok_rows.size());
      for (const auto* row : ok_rows) values.push_back(Parse((*row)[c]));
      s.metrics.emplace_back(table.columns[c], Summarize(values, runs));
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::string SweepSummaryJson(const Study& study, const std::vector<CaseSummary>& cases) {
  nlohmann::ordered_json j;
  j["study"] = study.name;
  j["description"] = study.description;
  j["scenario"] = study.scenario_ref;
  j["seed"] = study.seed;
  j["draws"] = study.draws;
  j["grid_points"] = study.GridSize();
  j["runs"] = study.NumRuns();
  auto& vars = j["varied"];
  vars = nlohmann::ordered_json::array();
  for (const Variable& v : study.variables) {
    vars.push_back({{"keys", v.keys}, {"values", VariableText(v)}});
  }
  auto& out = j["cases"];
  out = nlohmann::ordered_json::array();
  auto number = [](double x) -> nlohmann::ordered_json {
    if (!std::isfinite(x)) return nullptr;
    return x;
  };
  for (const CaseSummary& c : cases) {
    nlohmann::ordered_json cj;
    cj["controller"] = c.controller;
    cj["fault"] = c.fault;
    cj["runs"] = c.runs;
    cj["reached_end"] = c.ok;
    cj["failed"] = c.failed;
    cj["invalid"] = c.invalid;
    cj["share_left_envelope"] = c.Share(c.envelope_exit);
    cj["share_rsd_exceeded"] = c.Share(c.rsd_exceeded);
    cj["share_rtf_exceeded"] = c.Share(c.rtf_exceeded);
    cj["share_failed"] = c.Share(c.failed);
    cj["share_invalid"] = c.Share(c.invalid);
    auto& metrics = cj["metrics"];
    metrics = nlohmann::ordered_json::object();
    for (const auto& [name, s] : c.metrics) {
      metrics[name] = {{"count", s.count},         {"mean", number(s.mean)},
                       {"std", number(s.std_dev)}, {"p5", number(s.p5)},
                       {"p50", number(s.p50)},     {"p95", number(s.p95)},
                       {"worst", number(s.worst)}, {"worst_run", s.worst_run}};
    }
    out.push_back(std::move(cj));
  }
  return j.dump(2) + "\n";
}

std::string SweepSummaryMarkdown(const Study& study, const std::vector<CaseSummary>& cases) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out, "# suspsim sweep: study `{}`\n\n", study.name);
  if (!study.description.empty()) fmt::format_to(out, "{}\n\n", study.description);
  fmt::format_to(out,
                 "Base scenario `{}`; {} runs ({} grid points x {} draws), seed {}; "
                 "one row per run and case in `runs.csv`.\n\n",
                 study.scenario_ref, study.NumRuns(), study.GridSize(), study.draws, study.seed);
  if (!study.fixed.empty()) {
    fmt::format_to(out, "Fixed changes of the base scenario:\n\n");
    for (const auto& [key, value] : study.fixed) {
      if (const double* x = std::get_if<double>(&value)) {
        fmt::format_to(out, "- `{}` = {}\n", key, *x);
      } else {
        fmt::format_to(out, "- `{}` = \"{}\"\n", key, std::get<std::string>(value));
      }
    }
    fmt::format_to(out, "\n");
  }
  if (!study.variables.empty()) {
    fmt::format_to(out, "Varied values:\n\n");
    for (const Variable& v : study.variables) {
      fmt::format_to(out, "- {}: {}\n", Keys(v), VariableText(v));
    }
    fmt::format_to(out, "\n");
  }
  fmt::format_to(out,
                 "## Outcomes\n\nShares of all runs of a case. Left the envelope: the heave or "
                 "pitch (or the full car's roll) error reached beta delta(t) of `[envelope.*]`; "
                 "RSD > 1: a peak "
                 "|relative suspension deflection| above 1 in some window; RTF > 1: a per-wheel "
                 "relative tire force above 1 (the wheel would lift off, errata E7); failed: the "
                 "simulation stopped early (its cause is in runs.csv); invalid: the scenario "
                 "rejected the run's values.\n\n");
  fmt::format_to(
      out,
      "| controller | fault | runs | left envelope | RSD > 1 | RTF > 1 | failed | invalid |\n");
  fmt::format_to(out, "|---|---|---:|---:|---:|---:|---:|---:|\n");
  for (const CaseSummary& c : cases) {
    fmt::format_to(out, "| {} | {} | {} | {} | {} | {} | {} | {} |\n", c.controller, c.fault,
                   c.runs, Percent(c.envelope_exit, c.runs), Percent(c.rsd_exceeded, c.runs),
                   Percent(c.rtf_exceeded, c.runs), Percent(c.failed, c.runs),
                   Percent(c.invalid, c.runs));
  }
  fmt::format_to(out,
                 "\n## Metrics\n\nOver the runs that reached their end: mean, standard "
                 "deviation, 5th / 50th / 95th percentile and the worst (largest) value with its "
                 "run index. `METRIC@WINDOW` as in runs.csv.\n");
  for (const CaseSummary& c : cases) {
    fmt::format_to(out, "\n### {} / fault {} ({} of {} runs reached the end)\n\n", c.controller,
                   c.fault, c.ok, c.runs);
    fmt::format_to(out, "| metric | mean | std | p5 | p50 | p95 | worst | worst run |\n");
    fmt::format_to(out, "|---|---:|---:|---:|---:|---:|---:|---:|\n");
    for (const auto& [name, s] : c.metrics) {
      if (s.count == 0) {
        fmt::format_to(out, "| {} | - | - | - | - | - | - | - |\n", name);
        continue;
      }
      fmt::format_to(out, "| {} | {:.4g} | {:.3g} | {:.4g} | {:.4g} | {:.4g} | {:.4g} | {} |\n",
                     name, s.mean, s.std_dev, s.p5, s.p50, s.p95, s.worst, s.worst_run);
    }
  }
  return fmt::to_string(b);
}

}  // namespace suspsim::sweep
