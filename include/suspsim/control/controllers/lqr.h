#pragma once
/// @file lqr.h
/// The linear-quadratic (H2) optimal full-state feedback of lqr_design.h as a controller:
/// u = -K x on the road-relative state [front, rear suspension deflection, front, rear tire
/// deflection, z_s_dot, psi_dot, z_uf_dot, z_ur_dot], built once from the NOMINAL model. The tire
/// deflections need the road height under each wheel: the measurement's road input (as a tire
/// deflection or wheel-load sensor would give it; docs/baselines.md). Deflections use the
/// small-angle arms of the design's model.

#include "suspsim/control/controller.h"
#include "suspsim/control/lqr_design.h"

namespace suspsim {

class Lqr {
 public:
  using State = std::array<double, 0>;
  using Measurement = suspsim::Measurement;
  /// Solves the design (throws std::invalid_argument on bad weights or nominal parameters,
  /// std::runtime_error when the Riccati equation has no stabilising solution).
  Lqr(const LqrWeights& weights, const HalfCarParams& nominal);
  State InitialState() const noexcept { return {}; }
  /// Signals: force_front_N, force_rear_N, tire_deflection_front_m, tire_deflection_rear_m.
  ControlOutput Compute(const Measurement& y, const State& s, State& s_dot) const noexcept;
  std::span<const std::string_view> SignalNames() const noexcept;
  std::span<const std::string_view> StateNames() const noexcept { return {}; }
  const HalfCarParams& nominal() const noexcept { return nominal_; }
  const LqrGain& gain() const noexcept { return k_; }

  /// The design's state of a measurement (LqrStateIndex order).
  static Eigen::Matrix<double, kLqrNumStates, 1> DesignState(const HalfCarState& x,
                                                             const RoadInput& road, double c_m,
                                                             double d_m) noexcept;

 private:
  HalfCarParams nominal_;
  LqrGain k_;
};

}  // namespace suspsim
