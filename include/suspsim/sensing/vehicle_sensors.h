#pragma once
/// @file vehicle_sensors.h
/// The sensors a production car carries, for output feedback: a vertical accelerometer on the
/// body above each axle, a suspension deflection (ride height) sensor per axle, and optionally
/// a vertical accelerometer on each wheel. None of them measures the absolute heave, a
/// velocity or the road; a state estimator (estimation/kalman_filter.h) reconstructs the 8
/// states from them (docs/estimation.md says what it can and cannot know).

#include <array>
#include <cstdint>
#include <string_view>

#include "suspsim/sensing/corner_sensors.h"
#include "suspsim/vehicle/half_car.h"

namespace suspsim {

enum VehicleChannel : int {
  kBodyAccelFront = 0,   ///< d^2/dt^2 (z_s - c sin psi), m/s^2
  kBodyAccelRear = 1,    ///< d^2/dt^2 (z_s + d sin psi), m/s^2
  kRideHeightFront = 2,  ///< z_s - c sin psi - z_uf (the front deflection), m
  kRideHeightRear = 3,   ///< z_s + d sin psi - z_ur, m
  kWheelAccelFront = 4,  ///< z_uf'', m/s^2
  kWheelAccelRear = 5,   ///< z_ur'', m/s^2
  kNumVehicleChannels = 6
};
using VehicleReading = std::array<double, kNumVehicleChannels>;

/// The channels' names with their units: the keys of the scenario file's sensor tables.
inline constexpr const std::array<std::string_view, kNumVehicleChannels>& kVehicleChannelKeys =
    kHalfCarChannelKeys;

/// What the controller is given: the exact (or noisy, delayed) state, or the estimate from the
/// production sensors.
enum class Feedback { kState, kEstimated };

/// The production sensors of the half car (corner_sensors.h, two corners: front and rear).
using VehicleSensorConfig = CornerSensorConfig<2>;
static_assert(VehicleSensorConfig::kChannels == kNumVehicleChannels);

/// The noise-free readings of every channel on the car with parameters p at state x whose
/// derivative is x_dot (the body points' accelerations with the exact kinematics of the
/// pitch, the deflections of CalcSuspensionForces).
VehicleReading VehicleSensorTruth(const HalfCarParams& p, const HalfCarState& x,
                                  const HalfCarState& x_dot) noexcept;

}  // namespace suspsim
