#include "result_dict.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace py = pybind11;

namespace suspsim::python {
namespace {

constexpr std::size_t kNumColumns = kNumTrajectoryColumns;

}  // namespace

py::dict MetricsDict(const RunReport& report) {
  py::dict windows;
  for (const WindowMetrics& m : report.windows) {
    py::dict w;
    w["start_s"] = m.window.start_s;
    w["end_s"] = m.window.end_s;
    w["num_samples"] = m.num_samples;
    for (const auto& [name, value] : MetricFields(m)) w[py::str(std::string(name))] = value;
    windows[py::str(m.window.name)] = w;
  }
  for (const ModelWindowMetrics& m : report.model_windows) {
    py::dict w;
    w["start_s"] = m.window.start_s;
    w["end_s"] = m.window.end_s;
    w["num_samples"] = m.num_samples;
    for (const auto& [name, value] : m.values) w[py::str(name)] = value;
    windows[py::str(m.window.name)] = w;
  }
  return windows;
}

namespace {

py::dict Status(const SimulationStatus& s) {
  py::dict d;
  d["reason"] = std::string(TerminationName(s.reason));
  d["ok"] = s.ok();
  d["t_s"] = s.t_s;
  d["message"] = s.message;
  d["steps"] = s.steps;
  d["rhs_evaluations"] = s.rhs_evaluations;
  return d;
}

py::list Exits(const RunReport& report) {
  py::list exits;
  for (const EnvelopeEpisode& e : report.envelope_exits) {
    py::dict d;
    d["channel"] = e.channel;
    d["start_s"] = e.start_s;
    d["end_s"] = e.end_s;
    d["worst_excess"] = e.worst_excess;
    d["worst_ratio"] = e.worst_ratio;
    exits.append(d);
  }
  return exits;
}

py::dict Assemble(const std::vector<std::string>& columns, const py::dict& arrays,
                  const RunReport& report, const SimulationStatus& status) {
  py::dict d;
  d["columns"] = columns;
  d["arrays"] = arrays;
  d["metrics"] = MetricsDict(report);
  d["status"] = Status(status);
  d["envelope_exits"] = Exits(report);
  d["summary_json"] = RunSummaryJson(report);
  d["scenario_toml"] = report.scenario_toml;
  return d;
}

}  // namespace

py::dict ResultDict(const SimulationResult& result, const RunReport& report,
                    const Scenario& scenario) {
  std::vector<std::string> columns = TrajectoryColumns();
  if (columns.size() != kNumColumns) {
    throw std::logic_error("suspsim._suspsim: TrajectoryColumns() has " +
                           std::to_string(columns.size()) + " columns, the binding " +
                           std::to_string(kNumColumns) + "; update python/src/result_dict.cc");
  }
  const Trajectory& traj = result.trajectory;
  const std::size_t n = traj.samples.size();
  const std::size_t num_signals = traj.signal_names.size();
  std::vector<py::array_t<double>> arrays;
  arrays.reserve(kNumColumns + num_signals);
  for (std::size_t c = 0; c < kNumColumns + num_signals; ++c) {
    arrays.emplace_back(static_cast<py::ssize_t>(n));
  }
  std::vector<double*> out;
  out.reserve(arrays.size());
  for (auto& a : arrays) out.push_back(a.mutable_data());
  for (std::size_t i = 0; i < n; ++i) {
    const Sample& s = traj.samples[i];
    const auto row = TrajectoryRow(s, scenario.heave_envelope, scenario.pitch_envelope);
    for (std::size_t c = 0; c < kNumColumns; ++c) out[c][i] = row[c];
    for (std::size_t k = 0; k < num_signals; ++k) out[kNumColumns + k][i] = s.signals[k];
  }
  for (const std::string& name : traj.signal_names) columns.push_back(name);

  py::dict by_name;
  for (std::size_t c = 0; c < columns.size(); ++c) by_name[py::str(columns[c])] = arrays[c];
  return Assemble(columns, by_name, report, result.status);
}

py::dict ModelResultDict(const CaseRun& run) {
  const ColumnTrajectory& t = run.model_trajectory;
  const std::size_t n = t.num_rows();
  const std::size_t width = t.columns.size();
  py::dict by_name;
  for (std::size_t c = 0; c < width; ++c) {
    py::array_t<double> a(static_cast<py::ssize_t>(n));
    double* out = a.mutable_data();
    for (std::size_t i = 0; i < n; ++i) out[i] = t.values[i * width + c];
    by_name[py::str(t.columns[c])] = a;
  }
  return Assemble(t.columns, by_name, run.report, run.status);
}

}  // namespace suspsim::python
