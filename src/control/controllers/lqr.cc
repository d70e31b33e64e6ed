#include "suspsim/control/controllers/lqr.h"

#include <array>

namespace suspsim {
namespace {

constexpr std::array<std::string_view, 4> kSignalNames{
    "force_front_N", "force_rear_N", "tire_deflection_front_m", "tire_deflection_rear_m"};

}  // namespace

Lqr::Lqr(const LqrWeights& weights, const HalfCarParams& nominal)
    : nominal_(nominal), k_(DesignLqr(nominal, weights).k) {}

Eigen::Matrix<double, kLqrNumStates, 1> Lqr::DesignState(const HalfCarState& x,
                                                         const RoadInput& road, double c_m,
                                                         double d_m) noexcept {
  Eigen::Matrix<double, kLqrNumStates, 1> z;
  z[kLqrDeflectionFront] = x[kZs] - c_m * x[kPitch] - x[kZuf];
  z[kLqrDeflectionRear] = x[kZs] + d_m * x[kPitch] - x[kZur];
  z[kLqrTireFront] = x[kZuf] - road.z_front_m;
  z[kLqrTireRear] = x[kZur] - road.z_rear_m;
  z[kLqrHeaveRate] = x[kZsDot];
  z[kLqrPitchRate] = x[kPitchDot];
  z[kLqrWheelFrontRate] = x[kZufDot];
  z[kLqrWheelRearRate] = x[kZurDot];
  return z;
}

ControlOutput Lqr::Compute(const Measurement& y, const State&, State&) const noexcept {
  const double c = nominal_.cg_to_front_axle_m;
  const double d = nominal_.cg_to_rear_axle_m;
  const Eigen::Matrix<double, kLqrNumStates, 1> z = DesignState(y.x, y.road, c, d);
  const Eigen::Vector2d u = -(k_ * z);
  ControlOutput out;
  out.command = CombineForces({u[0], u[1]}, c, d);
  out.signals[0] = u[0];
  out.signals[1] = u[1];
  out.signals[2] = z[kLqrTireFront];
  out.signals[3] = z[kLqrTireRear];
  return out;
}

std::span<const std::string_view> Lqr::SignalNames() const noexcept { return kSignalNames; }

}  // namespace suspsim
