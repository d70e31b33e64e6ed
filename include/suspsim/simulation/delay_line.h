#pragma once
/// @file delay_line.h
/// One stage of sampled-data control: a delay of whole control periods, for any value (a
/// sensor's reading, a controller's output). Nothing in it knows a vehicle.

#include <cmath>
#include <cstddef>
#include <vector>

namespace suspsim {

/// Whole control periods in a delay of delay_s (0 in continuous-time control).
inline long DelayPeriods(double delay_s, double control_period_s) noexcept {
  return control_period_s > 0.0 ? std::lround(delay_s / control_period_s) : 0;
}

/// A delay of whole control periods (a sensor's, or the controller's computation delay): Push gives
/// the reading of `periods` instants ago, and before the first of them the reading at rest (Start).
/// A ring of periods + 1 readings, sized once.
template <class Reading>
class DelayLine {
 public:
  explicit DelayLine(long periods = 0)
      : periods_(periods), history_(static_cast<std::size_t>(periods + 1)) {}
  void Start(const Reading& at_rest) noexcept {
    at_rest_ = at_rest;
    count_ = 0;
  }
  Reading Push(const Reading& now) noexcept {
    if (periods_ == 0) return now;
    const auto size = static_cast<long long>(history_.size());
    history_[static_cast<std::size_t>(count_ % size)] = now;
    const long long past = count_ - periods_;
    ++count_;
    return past >= 0 ? history_[static_cast<std::size_t>(past % size)] : at_rest_;
  }

 private:
  long periods_;
  std::vector<Reading> history_;
  Reading at_rest_{};
  long long count_{0};
};

}  // namespace suspsim
