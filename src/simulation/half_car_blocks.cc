#include "suspsim/simulation/half_car_blocks.h"

#include <cmath>

namespace suspsim {

HalfCarStateSensors::HalfCarStateSensors(const SensorConfig& sensors, double control_period_s)
    : noise_(sensors) {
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
  return measured;
}

}  // namespace suspsim
