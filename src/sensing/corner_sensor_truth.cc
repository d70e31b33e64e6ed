#include "suspsim/sensing/corner_sensor_truth.h"

#include <cmath>
#include <cstddef>

#include "suspsim/sensing/vehicle_sensors.h"

namespace suspsim {

SensorReadingOf<QuarterCar> SensorTruth(const QuarterCar&, const QuarterCar::State& x,
                                        const QuarterCar::State& x_dot) noexcept {
  return {x_dot[QuarterCar::kBodyRate], x[QuarterCar::kBody] - x[QuarterCar::kWheel],
          x_dot[QuarterCar::kWheelRate]};
}

SensorReadingOf<HalfCar> SensorTruth(const HalfCar& car, const HalfCar::State& x,
                                     const HalfCar::State& x_dot) noexcept {
  return VehicleSensorTruth(car.params(), x, x_dot);
}

SensorReadingOf<FullCar> SensorTruth(const FullCar& car, const FullCar::State& x,
                                     const FullCar::State& x_dot) noexcept {
  const double theta = x[FullCar::kPitchAngle];
  const double phi = x[FullCar::kRollAngle];
  const double theta_rate = x[FullCar::kPitchRate];
  const double phi_rate = x[FullCar::kRollRate];
  // d^2/dt^2 sin(a) = cos(a) a'' - sin(a) a'^2
  const double pitch_term =
      std::cos(theta) * x_dot[FullCar::kPitchRate] - std::sin(theta) * theta_rate * theta_rate;
  const double roll_term =
      std::cos(phi) * x_dot[FullCar::kRollRate] - std::sin(phi) * phi_rate * phi_rate;
  const FullCar::Suspension suspension = car.SuspensionOf(x);
  SensorReadingOf<FullCar> y{};
  for (int i = 0; i < 4; ++i) {
    const auto corner = static_cast<std::size_t>(i);
    y[corner] = x_dot[FullCar::kHeaveRate] - car.LongitudinalArm(i) * pitch_term +
                car.LateralArm(i) * roll_term;
    y[4 + corner] = suspension.deflection_m[corner];
    const int wheel_rate = FullCar::kWheel0 + 2 * i + 1;
    y[8 + corner] = x_dot[static_cast<std::size_t>(wheel_rate)];
  }
  return y;
}

}  // namespace suspsim
