#include "suspsim/sensing/vehicle_sensors.h"
#include "suspsim/vehicle/detail/fast_sincos.h"

#include <cmath>
#include <cstddef>
#include <string>

#include <fmt/format.h>

#include "suspsim/base/validation_error.h"

namespace suspsim {
namespace {

// Keys relative to the scenario file's [sensors] table, named by the channel.
void Reject(const char* table, std::size_t channel, double value, const char* problem) {
  throw ValidationError({.key = fmt::format("vehicle.{}.{}", table, kVehicleChannelKeys[channel]),
                         .value = fmt::format("{}", value),
                         .problem = problem,
                         .owner = "sensors"});
}

}  // namespace

void Validate(const VehicleSensorConfig& s) {
  for (std::size_t i = 0; i < kNumVehicleChannels; ++i) {
    const bool used = s.used(static_cast<int>(i));
    if (!std::isfinite(s.noise_std[i]) || s.noise_std[i] < 0.0) {
      Reject("noise_std", i, s.noise_std[i], "must be finite and >= 0");
    }
    if (used && s.noise_std[i] == 0.0) {
      Reject("noise_std", i, s.noise_std[i],
             "must be > 0 for a channel the estimator uses (its measurement noise covariance "
             "must be positive definite)");
    }
    if (!std::isfinite(s.bias[i])) Reject("bias", i, s.bias[i], "must be finite");
    if (!std::isfinite(s.resolution[i]) || s.resolution[i] < 0.0) {
      Reject("resolution", i, s.resolution[i], "must be finite and >= 0 (0: not quantised)");
    }
  }
}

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
