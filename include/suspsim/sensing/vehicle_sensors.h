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
inline constexpr std::array<std::string_view, kNumVehicleChannels> kVehicleChannelKeys{
    "body_accel_front_m_per_s2", "body_accel_rear_m_per_s2",   "ride_height_front_m",
    "ride_height_rear_m",        "wheel_accel_front_m_per_s2", "wheel_accel_rear_m_per_s2"};

/// What the controller is given: the exact (or noisy, delayed) state, or the estimate from the
/// production sensors.
enum class Feedback { kState, kEstimated };

/// The production sensors. Each reading is the true value plus its bias plus white Gaussian
/// noise, then quantised; the sensors' delay is SensorConfig::delay_s. The defaults are
/// typical automotive parts (docs/estimation.md): MEMS accelerometers of 0.05 m/s^2 noise in the
/// suspension band, ride-height sensors of 0.5 mm.
struct VehicleSensorConfig {
  bool wheel_accelerometers{false};  ///< the two wheel channels exist (read and used)
  VehicleReading noise_std{0.05, 0.05, 5e-4, 5e-4, 0.5, 0.5};  ///< per channel, its unit
  VehicleReading bias{};        ///< a constant offset per channel, unknown to the estimator
  VehicleReading resolution{};  ///< the quantum per channel; 0: not quantised
  bool operator==(const VehicleSensorConfig&) const = default;
  /// Channel i is read (the body accelerometers and ride heights always, the wheels' if set).
  bool used(int channel) const noexcept {
    return channel < kWheelAccelFront || wheel_accelerometers;
  }
};

/// Throws ValidationError (owner "sensors.vehicle"): noise and resolution finite and >= 0,
/// bias finite, and every used channel's noise > 0 (a Kalman filter needs R > 0).
void Validate(const VehicleSensorConfig& sensors);

/// The noise-free readings of every channel on the car with parameters p at state x whose
/// derivative is x_dot (the body points' accelerations with the exact kinematics of the
/// pitch, the deflections of CalcSuspensionForces).
VehicleReading VehicleSensorTruth(const HalfCarParams& p, const HalfCarState& x,
                                  const HalfCarState& x_dot) noexcept;

}  // namespace suspsim
