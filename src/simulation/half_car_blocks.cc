#include "suspsim/simulation/half_car_blocks.h"

#include <cmath>
#include <cstddef>
#include <span>
#include <utility>

#include <fmt/format.h>

namespace suspsim {

std::string HalfCarPlant::PhysicalViolation(const Sample& s) const {
  const double stroke = truth_.stroke_limit_m;
  const double deflection_limit = physics_.validity_deflection_factor * stroke;
  if (physics_.end_stops == EndStops::kNone && deflection_limit > 0.0) {
    for (const auto& [name, d] : {std::pair{"front", s.out.suspension.deflection_front_m},
                                  std::pair{"rear", s.out.suspension.deflection_rear_m}}) {
      if (std::abs(d) > deflection_limit) {
        return fmt::format(
            "the {} suspension deflection {:.4g} m exceeds {} z_M = {:.4g} m "
            "(plant.validity_deflection_factor; the model has no end stop: plant.end_stops)",
            name, d, physics_.validity_deflection_factor, deflection_limit);
      }
    }
  }
  const double force_limit = physics_.validity_force_N;
  if (force_limit > 0.0) {
    for (const auto& [name, f] :
         {std::pair{"front", s.wheels.front_N}, std::pair{"rear", s.wheels.rear_N}}) {
      if (std::abs(f) > force_limit) {
        return fmt::format(
            "the {} actuator force {:.4g} N exceeds {:.4g} N (plant.validity_force_N)", name, f,
            force_limit);
      }
    }
  }
  return {};
}

HalfCarStateSensors::HalfCarStateSensors(const SensorConfig& sensors, double control_period_s)
    : noise_(sensors),
      resolution_(sensors.resolution),
      quantised_(sensors.has_quantisation()),
      delay_(DelayPeriods(sensors.delay_s, control_period_s)) {}

HalfCarState HalfCarStateSensors::Measure(double, const HalfCarState& x) noexcept {
  HalfCarState measured = delay_.Push(x);  // x(t < 0) = x0
  noise_.Corrupt(measured);
  if (quantised_) {
    for (std::size_t i = 0; i < measured.size(); ++i) {
      measured[i] = Quantise(measured[i], resolution_[i]);
    }
  }
  return measured;
}

HalfCarVehicleSensors::HalfCarVehicleSensors(const HalfCarParams& truth,
                                             const SensorConfig& sensors, double control_period_s)
    : truth_(truth),
      config_(sensors.vehicle),
      noise_(sensors.vehicle.noise_std, sensors.seed),
      delay_(DelayPeriods(sensors.delay_s, control_period_s)) {}

void HalfCarVehicleSensors::Start(const HalfCarState& x0) noexcept {
  delay_.Start(VehicleSensorTruth(truth_, x0, HalfCarState{}));
}

VehicleReading HalfCarVehicleSensors::Measure(double, const HalfCarState& x,
                                              const HalfCarState& x_dot) noexcept {
  VehicleReading y = delay_.Push(VehicleSensorTruth(truth_, x, x_dot));
  for (std::size_t i = 0; i < y.size(); ++i) y[i] += config_.bias[i];
  // Only the used channels draw noise, so that adding the wheel channels does not change the
  // draws of the others.
  noise_.Corrupt(std::span<double>(y.data(), config_.wheel_accelerometers
                                                 ? std::size_t{kNumVehicleChannels}
                                                 : std::size_t{kWheelAccelFront}));
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = Quantise(y[i], config_.resolution[i]);
  return y;
}

}  // namespace suspsim
