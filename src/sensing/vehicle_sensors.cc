#include "suspsim/sensing/vehicle_sensors.h"
#include "suspsim/vehicle/detail/fast_sincos.h"

#include <cmath>
#include <cstddef>

namespace suspsim {
VehicleReading VehicleSensorTruth(const HalfCarParams& p, const HalfCarState& x,
                                  const HalfCarState& x_dot) noexcept {
  const double c = p.cg_to_front_axle_m;
  const double d = p.cg_to_rear_axle_m;
  const detail::SinCosValue pitch = detail::SinCos(x[kPitch]);
  const double s = pitch.sin;
  const double co = pitch.cos;
  const double rate_sq = x[kPitchDot] * x[kPitchDot];
  const double heave_acc = x_dot[kZsDot];
  const double pitch_acc = x_dot[kPitchDot];
  const SuspensionForces suspension = CalcSuspensionForces(p, x);
  VehicleReading y{};
  // d^2/dt^2 (z_s -+ c sin psi) = z_s'' -+ c (cos psi psi'' - sin psi psi'^2)
  y[kBodyAccelFront] = heave_acc - c * (co * pitch_acc - s * rate_sq);
  y[kBodyAccelRear] = heave_acc + d * (co * pitch_acc - s * rate_sq);
  y[kRideHeightFront] = suspension.deflection_front_m;
  y[kRideHeightRear] = suspension.deflection_rear_m;
  y[kWheelAccelFront] = x_dot[kZufDot];
  y[kWheelAccelRear] = x_dot[kZurDot];
  return y;
}

}  // namespace suspsim
