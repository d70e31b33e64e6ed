#pragma once
// RunCase's path for the quarter and the full car (run_case.h).

#include "suspsim/io/run_case.h"

namespace suspsim::detail {

/// RunCase for plant.model = quarter or full.
CaseRun RunVehicleCase(const Scenario& scenario, const CaseOptions& options);

}  // namespace suspsim::detail
