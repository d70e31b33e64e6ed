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

  /// The half car the simulator integrates (eq. 3 with E1/E2). Throws what
  /// Validate(HalfCarParams) throws.
  HalfCar(const HalfCarParams& params, MomentArms arms) : p_(params), arms_(arms) {
    Validate(params);
  }
  /// Its linearisation about the static equilibrium, M q'' + C q' + K q = Q(road, forces)
  /// (sin psi = psi, cos psi = 1): for linear analysis and for the identities that hold only at
  /// small angles (the split into two quarter cars when I = m_s c d).
  static HalfCar SmallAngle(const HalfCarParams& params);

  State Derivatives(const State& x, const Road& road, const Forces& u) const noexcept {
    return small_angle_ ? LinearDerivatives(x, road, u) : CalcDerivatives(p_, arms_, x, road, u);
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
  bool small_angle() const noexcept { return small_angle_; }

 private:
  State LinearDerivatives(const State& x, const Road& road, const Forces& u) const noexcept;

  HalfCarParams p_;
  MomentArms arms_;
  bool small_angle_{false};
  Matrix m_inv_k_{Matrix::Zero()};  ///< M^-1 K and M^-1 C of the small-angle model
  Matrix m_inv_c_{Matrix::Zero()};
};

}  // namespace suspsim
