#pragma once
/// @file corner_sensor_truth.h
/// What the production sensors of corner_sensors.h read on each vehicle model, noise-free: the
/// body point over each wheel's vertical acceleration (the exact kinematics of the body's
/// rotations), the suspension deflection, the wheel's vertical acceleration, from the state x
/// and its derivative x_dot.

#include <array>

#include "suspsim/sensing/corner_sensors.h"
#include "suspsim/vehicle/full_car.h"
#include "suspsim/vehicle/half_car_model.h"
#include "suspsim/vehicle/quarter_car.h"

namespace suspsim {

/// The corners (wheels) of a model.
template <class Model>
inline constexpr int kCornersOf = 0;
template <>
inline constexpr int kCornersOf<QuarterCar> = 1;
template <>
inline constexpr int kCornersOf<HalfCar> = 2;
template <>
inline constexpr int kCornersOf<FullCar> = 4;

/// The sensor configuration of a model.
template <class Model>
using SensorConfigOf = CornerSensorConfig<kCornersOf<Model>>;
template <class Model>
using SensorReadingOf = std::array<double, 3 * kCornersOf<Model>>;

/// z_s'', z_s - z_u, z_u''.
SensorReadingOf<QuarterCar> SensorTruth(const QuarterCar& car, const QuarterCar::State& x,
                                        const QuarterCar::State& x_dot) noexcept;
/// vehicle_sensors.h's VehicleSensorTruth of the car's parameters.
SensorReadingOf<HalfCar> SensorTruth(const HalfCar& car, const HalfCar::State& x,
                                     const HalfCar::State& x_dot) noexcept;
/// Corner i: d^2/dt^2 (z_s - x_i sin theta + y_i sin phi), the deflection delta_i of
/// FullCar::SuspensionOf, z_ui''.
SensorReadingOf<FullCar> SensorTruth(const FullCar& car, const FullCar::State& x,
                                     const FullCar::State& x_dot) noexcept;

}  // namespace suspsim
