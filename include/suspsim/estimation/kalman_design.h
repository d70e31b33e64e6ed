#pragma once
/// @file kalman_design.h
/// The steady-state Kalman filter of the half car on its NOMINAL model (docs/estimation.md).
///
/// Model (12 states): the 8 plant states of eq. (3) linearised about the equilibrium with
/// constant arms, and under each tire a road height z_r and a road velocity r_v:
///
///   z_r' = r_v - w_c z_r,   r_v' = w_h (q w - r_v),
///   w_c = 2 pi n_c v,   w_h = 2 pi n_h v,   q = pi n0 sqrt(2 Gd(n0) v),
///
/// w unit white noise. Between the two corners the height's spectrum is the ISO 8608 one,
/// Gd(n0) (n0/n)^2 (the first-order model of Hac 1985 is the limit w_h -> infinity): the
/// cut-off n_c keeps the absolute level, which no sensor sees, stable instead of a random walk,
/// and n_h, the tire's enveloping of short waves, gives the road velocity (which the tire
/// dampers, and so a wheel accelerometer, feel directly) a finite variance. Inputs: the actuator
/// forces F_uf, F_ur commanded for the period (held, zero-order hold), with a white force error of
/// force_noise_std_N per actuator and period for what the model does not know (lag, faults); it
/// enters the state through B_d and the accelerometers at once through D (added to their noise,
/// its correlation with the process noise neglected).
/// Outputs: the channels of vehicle_sensors.h that are used, y_k = C x_k + D u_{k-1} + v_k, sampled
/// at the end of the period over which u_{k-1} acted.
///
/// Exact discretisation over the control period T (zero-order hold on u, Van Loan's integral
/// for the process noise), the stationary prediction covariance from the discrete algebraic
/// Riccati equation (riccati.h), and the gain K = P C' (C P C' + R)^-1.

#include <vector>

#include <Eigen/Core>

#include "suspsim/sensing/vehicle_sensors.h"
#include "suspsim/vehicle/half_car.h"

namespace suspsim {

/// What the filter assumes of the road and of the forces it does not know. The defaults are an
/// ISO 8608 class C road at 20 m/s, the cut-off of the synthesised roads, and 100 N.
struct EstimatorConfig {
  double road_roughness_m3{256e-6};              ///< Gd(n0) at n0 = 0.1 cycle/m
  double road_speed_m_per_s{20.0};               ///< v
  double road_cutoff_cycle_per_m{0.011};         ///< n_c
  double road_velocity_cutoff_cycle_per_m{2.0};  ///< n_h
  double force_noise_std_N{100.0};               ///< per actuator, per control period
  bool operator==(const EstimatorConfig&) const = default;
};
/// Throws ValidationError (owner "estimator"): roughness, speed and cut-offs finite and > 0,
/// the velocity cut-off above the level's, force noise finite and >= 0.
void Validate(const EstimatorConfig& estimator);

/// Indices of the filter's state beyond the plant's.
inline constexpr int kRoadFrontState = kNumHalfCarStates;              ///< z_rf, m
inline constexpr int kRoadRearState = kNumHalfCarStates + 1;           ///< z_rr, m
inline constexpr int kRoadVelocityFrontState = kNumHalfCarStates + 2;  ///< r_vf, m/s
inline constexpr int kRoadVelocityRearState = kNumHalfCarStates + 3;   ///< r_vr, m/s
inline constexpr int kNumEstimatorStates = kNumHalfCarStates + 4;

/// The continuous model xi' = A xi + B u + G w (w: the road noises, one per wheel, unit
/// intensity). Sizes for the half car (n = 12 states, 2 actuators, p used channels); the
/// quarter and the full car's (corner_kalman_design.h) have n = 6 and 22, 1 and 4 actuators.
struct ContinuousEstimatorModel {
  Eigen::MatrixXd a;  ///< n x n
  Eigen::MatrixXd b;  ///< n x actuators
  Eigen::MatrixXd g;  ///< n x wheels
  Eigen::MatrixXd c;  ///< p x n, the used channels
  Eigen::MatrixXd d;  ///< p x actuators
};
ContinuousEstimatorModel LinearEstimatorModel(const HalfCarParams& nominal,
                                              const VehicleSensorConfig& sensors,
                                              const EstimatorConfig& estimator);

struct KalmanDesign {
  double period_s{};
  std::vector<int> channels;             ///< the sensor channel of each output row
  Eigen::MatrixXd a;                     ///< discrete transition, n x n
  Eigen::MatrixXd b;                     ///< discrete input (zero-order hold), n x actuators
  Eigen::MatrixXd c;                     ///< p x n
  Eigen::MatrixXd d;                     ///< p x actuators
  Eigen::MatrixXd q;                     ///< process noise covariance per period, n x n
  Eigen::MatrixXd r;                     ///< measurement noise covariance, p x p
  Eigen::MatrixXd predicted_covariance;  ///< P: the DARE's solution, before a measurement
  Eigen::MatrixXd filtered_covariance;   ///< (I - K C) P: after it
  Eigen::MatrixXd gain;                  ///< K, n x p
};

/// The discrete filter of a continuous model `m` over a control period T > 0: the exact
/// discretisation and the Riccati equation above. `channels` names the sensor channel of each
/// row of m.c, `noise_std` its noise (one per row), `force_noise_std_N` the force error per
/// actuator and period. Throws std::invalid_argument for T <= 0 or sizes that disagree, and
/// std::runtime_error when the Riccati equation has no stabilising solution. Serves every
/// vehicle model (corner_kalman_design.h).
KalmanDesign DiscretiseKalman(const ContinuousEstimatorModel& m, std::vector<int> channels,
                              const std::vector<double>& noise_std, double force_noise_std_N,
                              double period_s);

/// The half car's filter for a control period T > 0. Validates its inputs; throws
/// std::runtime_error when the Riccati equation has no stabilising solution.
KalmanDesign DesignKalman(const HalfCarParams& nominal, const VehicleSensorConfig& sensors,
                          const EstimatorConfig& estimator, double period_s);

}  // namespace suspsim
