#pragma once
/// @file kalman_filter.h
/// The steady-state Kalman filter of kalman_design.h (or corner_kalman_design.h) at run time:
/// one prediction and one correction per control period, with fixed-size matrices (no
/// allocation after construction). At instant k it is given the readings y_k, taken at the end
/// of the period over which the force command u_{k-1} acted:
///
///   predict   xi_k|k-1 = Ad xi_k-1|k-1 + Bd u_{k-1}          (not at k = 0)
///   correct   xi_k|k   = xi_k|k-1 + K (y_k - C xi_k|k-1 - D u_{k-1})
///
/// and then told the command that acts over the next period (Command).

#include <array>
#include <cstddef>
#include <stdexcept>

#include <Eigen/Core>

#include "suspsim/estimation/kalman_design.h"
#include "suspsim/sensing/vehicle_sensors.h"
#include "suspsim/vehicle/half_car.h"

namespace suspsim {

/// The filter of a model of `Plant` plant states (the first of its N states), `Channels` sensor
/// channels (the design's used ones, by index) and `Inputs` actuator forces.
template <int N, int Plant, int Channels, int Inputs>
class SteadyKalmanFilter {
 public:
  static constexpr int kN = N;
  using Vector = Eigen::Matrix<double, N, 1>;
  using PlantState = std::array<double, Plant>;
  using Reading = std::array<double, Channels>;
  /// Every channel a car can have: the ones the design does not use are zero rows of C and D
  /// and zero columns of K, so that all products have fixed sizes (unrolled, no dynamic
  /// kernel) and add exact zeros for them.
  using Readings = Eigen::Matrix<double, Channels, 1>;
  using CommandVector = Eigen::Matrix<double, Inputs, 1>;

  /// Throws std::invalid_argument when the design's sizes are not this filter's.
  explicit SteadyKalmanFilter(const KalmanDesign& design)
      : num_channels_(static_cast<int>(design.channels.size())) {
    if (design.a.rows() != N || design.a.cols() != N || design.b.rows() != N ||
        design.b.cols() != Inputs || num_channels_ > Channels || design.c.rows() != num_channels_ ||
        design.c.cols() != N || design.d.rows() != num_channels_ || design.d.cols() != Inputs ||
        design.gain.rows() != N || design.gain.cols() != num_channels_) {
      throw std::invalid_argument(
          "SteadyKalmanFilter: the design's sizes are not the filter's (states, channels, "
          "inputs)");
    }
    a_ = design.a;
    b_ = design.b;
    for (int i = 0; i < num_channels_; ++i) {
      channels_[static_cast<std::size_t>(i)] = design.channels[static_cast<std::size_t>(i)];
      c_.row(i) = design.c.row(i);
      d_.row(i) = design.d.row(i);
      k_.col(i) = design.gain.col(i);
    }
  }

  /// The estimate before the first reading: the plant state x0 and a level road.
  void Start(const PlantState& x0) noexcept {
    xi_.setZero();
    for (int i = 0; i < Plant; ++i) xi_(i) = x0[static_cast<std::size_t>(i)];
    u_.setZero();
    started_ = false;
  }
  /// One period: the prediction (after the first instant) and the correction on the used
  /// channels of `reading`. Returns the plant states of the corrected estimate.
  PlantState Update(const Reading& reading) noexcept {
    if (started_) xi_ = a_ * xi_ + b_ * u_;
    started_ = true;
    Readings y = Readings::Zero();  // rows past num_channels_ stay zero, as C's and D's
    for (int i = 0; i < num_channels_; ++i) {
      y(i) = reading[static_cast<std::size_t>(channels_[static_cast<std::size_t>(i)])];
    }
    xi_ += k_ * (y - c_ * xi_ - d_ * u_);
    PlantState x{};
    for (int i = 0; i < Plant; ++i) x[static_cast<std::size_t>(i)] = xi_(i);
    return x;
  }
  /// The force command acting from now to the next instant.
  void SetCommand(const CommandVector& u) noexcept { u_ = u; }

  const Vector& estimate() const noexcept { return xi_; }

 private:
  Eigen::Matrix<double, N, N> a_;
  Eigen::Matrix<double, N, Inputs> b_;
  Eigen::Matrix<double, Channels, N> c_ = Eigen::Matrix<double, Channels, N>::Zero();
  Eigen::Matrix<double, Channels, Inputs> d_ = Eigen::Matrix<double, Channels, Inputs>::Zero();
  Eigen::Matrix<double, N, Channels> k_ = Eigen::Matrix<double, N, Channels>::Zero();
  std::array<int, Channels> channels_{};
  int num_channels_{0};
  Vector xi_ = Vector::Zero();
  CommandVector u_ = CommandVector::Zero();
  bool started_{false};
};

/// The half car's filter: its 8 states, 6 channels and the front and rear forces.
class KalmanFilter
    : public SteadyKalmanFilter<kNumEstimatorStates, kNumHalfCarStates, kNumVehicleChannels, 2> {
 public:
  using SteadyKalmanFilter::SteadyKalmanFilter;
  /// The force command acting from now to the next instant.
  void Command(const WheelForces& u) noexcept { SetCommand(CommandVector(u.front_N, u.rear_N)); }
};

}  // namespace suspsim
