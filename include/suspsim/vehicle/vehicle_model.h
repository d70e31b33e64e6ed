#pragma once
/// @file vehicle_model.h
/// What a vehicle model provides, as a concept: the quarter car (quarter_car.h) and the half
/// car (half_car_model.h) satisfy it, and what is written against it (the plant block
/// VehiclePlant below, the modal and energy checks of the tests) serves every model.
///
/// A model is a mechanical system of n degrees of freedom q (heave z_s first, then the body's
/// rotations, then the wheels), its state x = (q_0, q_0', q_1, q_1', ...), driven by the road
/// under each wheel and the actuators' forces. Linearised about the static equilibrium it is
///   M q'' + C q' + K q = B_road (road heights and rates) + B_u u,
/// and MassMatrix, DampingMatrix and StiffnessMatrix return M, C and K, written from the model's
/// energy: a test checks them against the Jacobian of Derivatives, so that the equations a
/// newcomer reads are those the simulator integrates.

#include <cmath>
#include <concepts>
#include <cstddef>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "suspsim/base/blocks.h"

namespace suspsim {

// clang-format off
template <class V>
concept VehicleModel = requires(const V& v, const typename V::State& x,
                                const typename V::Road& road, const typename V::Forces& u) {
  requires BlockState<typename V::State>;
  { V::kName } -> std::convertible_to<std::string_view>;
  requires std::tuple_size_v<typename V::State> == 2 * V::kDegreesOfFreedom;
  { v.Derivatives(x, road, u) } noexcept -> std::same_as<typename V::State>;
  { v.MassMatrix() } -> std::same_as<Eigen::Matrix<double, V::kDegreesOfFreedom, V::kDegreesOfFreedom>>;
  { v.DampingMatrix() } -> std::same_as<Eigen::Matrix<double, V::kDegreesOfFreedom, V::kDegreesOfFreedom>>;
  { v.StiffnessMatrix() } -> std::same_as<Eigen::Matrix<double, V::kDegreesOfFreedom, V::kDegreesOfFreedom>>;
  { v.MechanicalEnergy(x) } noexcept -> std::same_as<double>;
};
// clang-format on

/// A vehicle model on a road: the plant block of the closed loop (blocks.h, PlantModel).
/// `RoadFn` maps t (s) to the model's Road; the sample logs time, state, its derivative and the
/// forces applied.
template <VehicleModel V, class RoadFn>
class VehiclePlant {
 public:
  using State = typename V::State;
  using Road = typename V::Road;
  using Forces = typename V::Forces;
  struct Sample {
    double t_s{};
    State x{};
    State x_dot{};
    Road road{};
    Forces forces{};     ///< delivered to the plant
    Forces commanded{};  ///< asked of the actuators (the actuation's `commanded`, if it has one)
    bool saturated{false};
  };

  VehiclePlant(V model, RoadFn road, std::vector<double> breakpoints = {})
      : model_(std::move(model)), road_(std::move(road)), breakpoints_(std::move(breakpoints)) {}

  Road RoadAt(double t_s) const noexcept { return road_(t_s); }
  State Derivatives(const State& x, const Road& road, const Forces& u) const noexcept {
    return model_.Derivatives(x, road, u);
  }
  std::vector<double> Breakpoints(double t_end_s) const {
    std::vector<double> inside;
    for (const double t : breakpoints_) {
      if (t > 0.0 && t < t_end_s) inside.push_back(t);
    }
    return inside;
  }
  template <class Parts>
  Sample MakeSample(const Parts& p) const noexcept {
    Sample s{p.t_s, p.x, p.x_dot, p.road, p.delivered.forces};
    if constexpr (requires { p.delivered.commanded; }) s.commanded = p.delivered.commanded;
    if constexpr (requires { p.delivered.saturated; }) s.saturated = p.delivered.saturated;
    return s;
  }
  const V& model() const noexcept { return model_; }

  /// The loop stops at the first sample that is not finite (found by argument-dependent lookup).
  friend bool IsFinite(const Sample& s) noexcept {
    for (const double v : s.x) {
      if (!std::isfinite(v)) return false;
    }
    for (const double v : s.x_dot) {
      if (!std::isfinite(v)) return false;
    }
    return true;
  }

 private:
  V model_;
  RoadFn road_;
  std::vector<double> breakpoints_;
};

}  // namespace suspsim
