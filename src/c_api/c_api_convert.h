#pragma once
// Conversions between the C structs of controller_c.h and the C++ aggregates, field by field.

#include "suspsim/control/controller_config.h"
#include "suspsim/controller_c.h"
#include "suspsim/vehicle/half_car.h"

namespace suspsim::c_api {

HalfCarParams ToCpp(const suspsim_half_car_params& p) noexcept;
suspsim_half_car_params ToC(const HalfCarParams& p) noexcept;
/// Throws std::invalid_argument for a kind outside the enum.
ControllerConfig ToCpp(const suspsim_controller_config& c);
suspsim_controller_config ToC(const ControllerConfig& c) noexcept;

}  // namespace suspsim::c_api
