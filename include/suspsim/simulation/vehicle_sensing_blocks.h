#pragma once
/// @file vehicle_sensing_blocks.h
/// The sensing stages of sampled-data control for every vehicle model (vehicle_model.h): the
/// exact state delayed by whole control periods, and the production sensors of
/// corner_sensors.h with the Kalman filter of corner_kalman_design.h. (The half car's own
/// blocks, with noise on the measured state too, are in half_car_blocks.h.)

#include <cstddef>
#include <span>
#include <type_traits>
#include <utility>

#include "suspsim/actuation/actuation.h"
#include "suspsim/actuation/channel_allocation.h"
#include "suspsim/estimation/corner_kalman_design.h"
#include "suspsim/estimation/kalman_filter.h"
#include "suspsim/sensing/corner_sensor_truth.h"
#include "suspsim/simulation/delay_line.h"

namespace suspsim {

/// The exact state, delayed by whole control periods (x(t < 0) = x0).
template <class State>
class DelayedStateSensors {
 public:
  using Reading = State;
  DelayedStateSensors(double delay_s, double control_period_s)
      : delay_(DelayPeriods(delay_s, control_period_s)) {}
  void Start(const State& x0) noexcept { delay_.Start(x0); }
  State Measure(double, const State& x) noexcept { return delay_.Push(x); }

 private:
  DelayLine<State> delay_;
};

/// The production sensors on the true car: each channel read from the state and its
/// derivative, delayed by whole control periods (the car at rest in x0 before t = 0), plus its
/// bias and seeded Gaussian noise (sensors.seed), then quantised. Only the used channels draw
/// noise, so that adding the wheel channels does not change the draws of the others.
template <class Model>
class CornerSensors {
 public:
  using State = typename Model::State;
  using Reading = SensorReadingOf<Model>;
  CornerSensors(Model truth, const SensorConfigOf<Model>& config, const SensorConfig& sensors,
                double control_period_s)
      : truth_(std::move(truth)),
        config_(config),
        noise_(config.noise_std, sensors.seed),
        delay_(DelayPeriods(sensors.delay_s, control_period_s)) {}
  void Start(const State& x0) noexcept { delay_.Start(SensorTruth(truth_, x0, State{})); }
  Reading Measure(double, const State& x, const State& x_dot) noexcept {
    Reading y = delay_.Push(SensorTruth(truth_, x, x_dot));
    for (std::size_t i = 0; i < y.size(); ++i) y[i] += config_.bias[i];
    noise_.Corrupt(std::span<double>(y.data(), static_cast<std::size_t>(config_.NumUsed())));
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = Quantise(y[i], config_.resolution[i]);
    return y;
  }

 private:
  Model truth_;
  SensorConfigOf<Model> config_;
  SensorNoise noise_;
  DelayLine<Reading> delay_;
};

/// The Kalman filter of the quarter or the full car as the loop's estimator: the readings in, the
/// plant state out, and the command that acts over the next period, saturated as the actuators will
/// (the one limit of the actuators the filter knows; their lag it does not).
template <class Model>
class CornerKalmanEstimator {
  static_assert(!std::is_same_v<Model, HalfCar>,
                "the half car's estimator block is HalfCarKalmanEstimator (half_car_blocks.h)");

 public:
  using State = typename Model::State;
  using Forces = typename Model::Forces;
  static constexpr int kInputs = kCornersOf<Model>;
  using Filter = SteadyKalmanFilter<kCornerEstimatorStates<Model>, 2 * Model::kDegreesOfFreedom,
                                    3 * kCornersOf<Model>, kInputs>;

  CornerKalmanEstimator(const KalmanDesign& design, const ActuatorConfig& actuators)
      : filter_(design), actuators_(actuators) {}
  void Start(const State& x0) noexcept { filter_.Start(x0); }
  State Estimate(double, const SensorReadingOf<Model>& reading) noexcept {
    return filter_.Update(reading);
  }
  void Command(const Forces& u) noexcept {
    typename Filter::CommandVector v;
    for (int i = 0; i < kInputs; ++i) v(i) = SaturateForce(actuators_, detail::ForceOf(u, i));
    filter_.SetCommand(v);
  }
  const Filter& filter() const noexcept { return filter_; }

 private:
  Filter filter_;
  ActuatorConfig actuators_;
};

}  // namespace suspsim
