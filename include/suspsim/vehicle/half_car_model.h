#pragma once
/// @file half_car_model.h
/// The paper's half car (half_car.h) as a VehicleModel (vehicle_model.h): q = (z_s, psi, z_uf,
/// z_ur), the actuators' forces F_uf and F_ur, the road under each axle.

#include <string_view>

#include <Eigen/Core>

#include "suspsim/vehicle/half_car.h"

namespace suspsim {

class HalfCar {
 public:
  static constexpr std::string_view kName{"half"};
  static constexpr int kDegreesOfFreedom = 4;
  using State = HalfCarState;
  using Road = RoadInput;
  using Forces = WheelForces;
  using Matrix = Eigen::Matrix<double, 4, 4>;

  /// Throws what Validate(HalfCarParams) throws.
  HalfCar(const HalfCarParams& params, MomentArms arms) : p_(params), arms_(arms) {
    Validate(params);
  }

  State Derivatives(const State& x, const Road& road, const Forces& u) const noexcept {
    return CalcDerivatives(p_, arms_, x, road, u);
  }
  HalfCarOutputs Outputs(const State& x, const Road& road) const noexcept {
    return CalcOutputs(p_, x, road);
  }

  /// M, C, K of the small-angle motion (sin psi = psi, cos psi = 1), from the deflections
  /// z_s - c psi - z_uf (front) and z_s + d psi - z_ur (rear) and the tire deflections.
  Matrix MassMatrix() const;
  Matrix DampingMatrix() const;
  Matrix StiffnessMatrix() const;

  double MechanicalEnergy(const State& x) const noexcept {
    return suspsim::MechanicalEnergy(p_, x);
  }

  const HalfCarParams& params() const noexcept { return p_; }
  MomentArms arms() const noexcept { return arms_; }

 private:
  HalfCarParams p_;
  MomentArms arms_;
};

}  // namespace suspsim
