#include "suspsim/simulation/half_car_blocks.h"

#include <cmath>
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
    : noise_(sensors), resolution_(sensors.resolution), quantised_(sensors.has_quantisation()) {
  if (control_period_s > 0.0) {
    delay_steps_ = std::lround(sensors.delay_s / control_period_s);
    history_.resize(static_cast<std::size_t>(delay_steps_ + 1));
  }
}

HalfCarState HalfCarStateSensors::Measure(double, const HalfCarState& x) noexcept {
  HalfCarState measured = x;
  if (delay_steps_ > 0) {
    // A ring of the last delay_steps_ + 1 readings; before that, x(t < 0) = x0.
    const auto size = static_cast<long long>(history_.size());
    history_[static_cast<std::size_t>(count_ % size)] = measured;
    const long long past = count_ - delay_steps_;
    measured = past >= 0 ? history_[static_cast<std::size_t>(past % size)] : initial_;
  }
  ++count_;
  noise_.Corrupt(measured);
  if (quantised_) {
    for (std::size_t i = 0; i < measured.size(); ++i) {
      measured[i] = Quantise(measured[i], resolution_[i]);
    }
  }
  return measured;
}

}  // namespace suspsim
