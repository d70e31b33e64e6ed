#pragma once
// A finished run as Python objects: every trajectory CSV column as a numpy array, the metrics
// per window, the status and the envelope exits (the content of `suspsim run`'s files).

#include <pybind11/pybind11.h>

#include "suspsim/io/output.h"
#include "suspsim/io/run_case.h"
#include "suspsim/scenario/scenario.h"

namespace suspsim::python {

/// {"columns": [names], "arrays": {name: float64 array}, "metrics": {window: {field: value}},
///  "status": {...}, "envelope_exits": [...], "summary_json": str, "scenario_toml": str}.
/// Columns are exactly the header of TrajectoryCsv(): TrajectoryColumns() then the
/// controller's signals; values are the unrounded doubles the CSV prints with 10 digits.
/// {window name: {"start_s", "end_s", "num_samples", every MetricFields() entry}}.
pybind11::dict MetricsDict(const RunReport& report);

pybind11::dict ResultDict(const SimulationResult& result, const RunReport& report,
                          const Scenario& scenario);

/// The same for the quarter or the full car: the columns of its CSV (vehicle_columns.h) and its
/// metrics by name (column_metrics.h).
pybind11::dict ModelResultDict(const CaseRun& run);

}  // namespace suspsim::python
