#include "suspsim/vehicle/half_car_model.h"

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

HalfCar::Matrix HalfCar::MassMatrix() const {
  const Matrix m = Vector4(p_.sprung_mass_kg, p_.pitch_inertia_kg_m2, p_.unsprung_mass_front_kg,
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
