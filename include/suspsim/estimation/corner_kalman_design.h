#pragma once
/// @file corner_kalman_design.h
/// The steady-state Kalman filter of any vehicle model (the quarter, the half and the full car)
/// on its nominal linear model: kalman_design.h's construction written once against the
/// VehicleModel concept (vehicle_model.h). Its state is the model's plant state followed by a
/// road level z_r under each wheel, then a road velocity r_v under each wheel, each wheel's
/// road the first-order-plus-enveloping ISO 8608 model of kalman_design.h (the wheels' roads
/// independent: the filter does not use the wheelbase delay or a track coherence). Its outputs
/// are the used channels of corner_sensors.h.
///
/// A and B are the model's own right-hand side differentiated at the static equilibrium by
/// central differences (the models are linear but for the sines of the body's angles in the
/// deflections: with a step of 1e-6 their error is below 1e-12 relative), C and D the sensors'
/// readings (corner_sensor_truth.h) differentiated the same way, the accelerations through the
/// state's derivative: y = h(x, x') with x' = A x + B u gives C = h_x + h_x' A, D = h_x' B. For
/// the half car this is the hand-written model of kalman_design.h (a unit test compares them).

#include "suspsim/estimation/kalman_design.h"
#include "suspsim/sensing/corner_sensor_truth.h"

namespace suspsim {

/// Index of wheel 0's road level in the filter's state (wheel w's is w after it, its road
/// velocity kCornersOf after that), and the filter's state count.
template <class Model>
inline constexpr int kRoadLevelState = 2 * Model::kDegreesOfFreedom;
template <class Model>
inline constexpr int kCornerEstimatorStates = 2 * Model::kDegreesOfFreedom + 2 * kCornersOf<Model>;

/// The continuous model of `nominal`, a model built without PlantPhysics (bilateral tires, no
/// end stops) and, for the half and the full car, with constant arms. Instantiated for
/// QuarterCar, HalfCar and FullCar.
template <class Model>
ContinuousEstimatorModel CornerEstimatorModel(const Model& nominal,
                                              const SensorConfigOf<Model>& sensors,
                                              const EstimatorConfig& estimator);

/// The filter for a control period T > 0. Validates the sensors and the estimator settings;
/// throws std::runtime_error when the Riccati equation has no stabilising solution.
template <class Model>
KalmanDesign DesignCornerKalman(const Model& nominal, const SensorConfigOf<Model>& sensors,
                                const EstimatorConfig& estimator, double period_s);

}  // namespace suspsim
