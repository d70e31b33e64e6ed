#include "suspsim/estimation/kalman_filter.h"

#include <cstddef>

namespace suspsim {

KalmanFilter::KalmanFilter(const KalmanDesign& design)
    : a_(design.a), b_(design.b), num_channels_(static_cast<int>(design.channels.size())) {
  for (int i = 0; i < num_channels_; ++i) {
    channels_[static_cast<std::size_t>(i)] = design.channels[static_cast<std::size_t>(i)];
    c_.row(i) = design.c.row(i);
    d_.row(i) = design.d.row(i);
    k_.col(i) = design.gain.col(i);
  }
}

void KalmanFilter::Start(const HalfCarState& x0) noexcept {
  xi_.setZero();
  for (int i = 0; i < kNumHalfCarStates; ++i) xi_(i) = x0[static_cast<std::size_t>(i)];
  u_.setZero();
  started_ = false;
}

HalfCarState KalmanFilter::Update(const VehicleReading& reading) noexcept {
  if (started_) xi_ = a_ * xi_ + b_ * u_;
  started_ = true;
  Readings y = Readings::Zero();  // rows past num_channels_ stay zero, as C's and D's
  for (int i = 0; i < num_channels_; ++i) {
    y(i) = reading[static_cast<std::size_t>(channels_[static_cast<std::size_t>(i)])];
  }
  xi_ += k_ * (y - c_ * xi_ - d_ * u_);
  HalfCarState x{};
  for (int i = 0; i < kNumHalfCarStates; ++i) x[static_cast<std::size_t>(i)] = xi_(i);
  return x;
}

}  // namespace suspsim
