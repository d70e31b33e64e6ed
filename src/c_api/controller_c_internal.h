#pragma once
// Private: the C controller's constructor, shared by the core's suspsim_controller_create and
// the scenario layer's suspsim_controller_create_from_scenario.

#include "suspsim/control/controller_config.h"
#include "suspsim/controller_c.h"
#include "suspsim/vehicle/half_car.h"

namespace suspsim::c_api {

/// Validates the nominal parameters, builds the controller and the C handle; throws what the
/// controller's constructor throws (the callers' Guard turns it into a status).
suspsim_status CreateController(const ControllerConfig& config, const HalfCarParams& nominal,
                                suspsim_controller** out);

}  // namespace suspsim::c_api
