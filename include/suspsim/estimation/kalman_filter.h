#pragma once
/// @file kalman_filter.h
/// The steady-state Kalman filter of kalman_design.h at run time: one prediction and one
/// correction per control period, with fixed-size matrices (no allocation after
/// construction). At instant k it is given the readings y_k, taken at the end of the period
/// over which the force command u_{k-1} acted:
///
///   predict   xi_k|k-1 = Ad xi_k-1|k-1 + Bd u_{k-1}          (not at k = 0)
///   correct   xi_k|k   = xi_k|k-1 + K (y_k - C xi_k|k-1 - D u_{k-1})
///
/// and then told the command that acts over the next period (Command).

#include <array>

#include <Eigen/Core>

#include "suspsim/estimation/kalman_design.h"
#include "suspsim/sensing/vehicle_sensors.h"
#include "suspsim/vehicle/half_car.h"

namespace suspsim {

class KalmanFilter {
 public:
  static constexpr int kN = kNumEstimatorStates;
  using Vector = Eigen::Matrix<double, kN, 1>;
  /// Every channel a car can have: the ones the design does not use are zero rows of C and D
  /// and zero columns of K, so that all products have fixed sizes (unrolled, no dynamic
  /// kernel) and add exact zeros for them.
  using Readings = Eigen::Matrix<double, kNumVehicleChannels, 1>;

  explicit KalmanFilter(const KalmanDesign& design);

  /// The estimate before the first reading: the plant state x0 and a level road.
  void Start(const HalfCarState& x0) noexcept;
  /// One period: the prediction (after the first instant) and the correction on the used
  /// channels of `reading`. Returns the 8 plant states of the corrected estimate.
  HalfCarState Update(const VehicleReading& reading) noexcept;
  /// The force command acting from now to the next instant.
  void Command(const WheelForces& u) noexcept { u_ << u.front_N, u.rear_N; }

  const Vector& estimate() const noexcept { return xi_; }

 private:
  Eigen::Matrix<double, kN, kN> a_;
  Eigen::Matrix<double, kN, 2> b_;
  Eigen::Matrix<double, kNumVehicleChannels, kN> c_ =
      Eigen::Matrix<double, kNumVehicleChannels, kN>::Zero();
  Eigen::Matrix<double, kNumVehicleChannels, 2> d_ =
      Eigen::Matrix<double, kNumVehicleChannels, 2>::Zero();
  Eigen::Matrix<double, kN, kNumVehicleChannels> k_ =
      Eigen::Matrix<double, kN, kNumVehicleChannels>::Zero();
  std::array<int, kNumVehicleChannels> channels_{};
  int num_channels_{0};
  Vector xi_ = Vector::Zero();
  Eigen::Matrix<double, 2, 1> u_ = Eigen::Matrix<double, 2, 1>::Zero();
  bool started_{false};
};

}  // namespace suspsim
