#pragma once
// RunCase's path for the quarter and the full car (run_case.h).

#include <string>
#include <vector>

#include "suspsim/io/run_case.h"

namespace suspsim::detail {

/// RunCase for plant.model = quarter or full.
CaseRun RunVehicleCase(const Scenario& scenario, const CaseOptions& options);

/// WindowMetricNames for plant.model = quarter or full.
std::vector<std::string> VehicleMetricNames(const Scenario& scenario);

}  // namespace suspsim::detail
