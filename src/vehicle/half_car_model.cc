#include "suspsim/vehicle/half_car_model.h"

#include <Eigen/LU>

namespace suspsim {
namespace {

using Vector4 = Eigen::Matrix<double, 4, 1>;

// sum of k g g^T over the two suspensions, plus the tires on the wheels' diagonal: the Hessian
// of k_f (g_f . q)^2 / 2 + k_r (g_r . q)^2 / 2 + k_tf z_uf^2 / 2 + k_tr z_ur^2 / 2.
HalfCar::Matrix Quadratic(const HalfCarParams& p, double front, double rear, double tire_front,
                          double tire_rear) {
  const Vector4 g_front(1.0, -p.cg_to_front_axle_m, -1.0, 0.0);
  const Vector4 g_rear(1.0, p.cg_to_rear_axle_m, 0.0, -1.0);
  HalfCar::Matrix m = front * g_front * g_front.transpose() + rear * g_rear * g_rear.transpose();
  m(2, 2) += tire_front;
  m(3, 3) += tire_rear;
  return m;
}

}  // namespace

HalfCar HalfCar::SmallAngle(const HalfCarParams& params) {
  HalfCar car(params, MomentArms::kConstant);
  car.small_angle_ = true;
  const Matrix m_inv = car.MassMatrix().inverse();
  car.m_inv_k_ = m_inv * car.StiffnessMatrix();
  car.m_inv_c_ = m_inv * car.DampingMatrix();
  return car;
}

// q'' = M^-1 (Q - K q - C q'): the tires pull the wheels toward the road, each actuator acts
// along its suspension's gradient (F_uf g_f + F_ur g_r: eq. 2's F_v and F_psi on the body,
// the reaction on the wheel).
HalfCar::State HalfCar::LinearDerivatives(const State& x, const Road& road,
                                          const Forces& u) const noexcept {
  const Vector4 q(x[kZs], x[kPitch], x[kZuf], x[kZur]);
  const Vector4 v(x[kZsDot], x[kPitchDot], x[kZufDot], x[kZurDot]);
  const double c = p_.cg_to_front_axle_m, d = p_.cg_to_rear_axle_m;
  const Vector4 generalised(u.front_N + u.rear_N, d * u.rear_N - c * u.front_N,
                            -u.front_N + p_.tire_stiffness_front_N_per_m * road.z_front_m +
                                p_.tire_damping_front_Ns_per_m * road.zdot_front_m_per_s,
                            -u.rear_N + p_.tire_stiffness_rear_N_per_m * road.z_rear_m +
                                p_.tire_damping_rear_Ns_per_m * road.zdot_rear_m_per_s);
  const Vector4 m_inv_q(generalised[0] / p_.sprung_mass_kg, generalised[1] / p_.pitch_inertia_kg_m2,
                        generalised[2] / p_.unsprung_mass_front_kg,
                        generalised[3] / p_.unsprung_mass_rear_kg);
  const Vector4 a = m_inv_q - m_inv_k_ * q - m_inv_c_ * v;
  return {x[kZsDot], a[0], x[kPitchDot], a[1], x[kZufDot], a[2], x[kZurDot], a[3]};
}

HalfCar::Matrix HalfCar::MassMatrix() const {
  Matrix m = Vector4(p_.sprung_mass_kg, p_.pitch_inertia_kg_m2, p_.unsprung_mass_front_kg,
                     p_.unsprung_mass_rear_kg)
                 .asDiagonal();
  return m;
}

HalfCar::Matrix HalfCar::DampingMatrix() const {
  return Quadratic(p_, p_.damper_front_Ns_per_m, p_.damper_rear_Ns_per_m,
                   p_.tire_damping_front_Ns_per_m, p_.tire_damping_rear_Ns_per_m);
}

HalfCar::Matrix HalfCar::StiffnessMatrix() const {
  return Quadratic(p_, p_.spring_front_N_per_m, p_.spring_rear_N_per_m,
                   p_.tire_stiffness_front_N_per_m, p_.tire_stiffness_rear_N_per_m);
}

}  // namespace suspsim
