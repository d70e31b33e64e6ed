#include "suspsim/vehicle/quarter_car.h"

#include "base/require.h"

namespace suspsim {

void Validate(const QuarterCarParams& p) {
  using detail::RequireNonNegative;
  using detail::RequirePositive;
  RequirePositive(p.sprung_mass_kg, "sprung_mass_kg");
  RequirePositive(p.unsprung_mass_kg, "unsprung_mass_kg");
  RequirePositive(p.spring_N_per_m, "spring_N_per_m");
  RequireNonNegative(p.damper_Ns_per_m, "damper_Ns_per_m");
  RequirePositive(p.tire_stiffness_N_per_m, "tire_stiffness_N_per_m");
  RequireNonNegative(p.tire_damping_Ns_per_m, "tire_damping_Ns_per_m");
  RequirePositive(p.stroke_limit_m, "stroke_limit_m");
  RequirePositive(p.gravity_m_per_s2, "gravity_m_per_s2");
}

QuarterCar::QuarterCar(const QuarterCarParams& params, const PlantPhysics& physics)
    : p_(params),
      physics_(physics),
      static_load_N_((params.sprung_mass_kg + params.unsprung_mass_kg) * params.gravity_m_per_s2),
      inverse_sprung_mass_(1.0 / params.sprung_mass_kg),
      inverse_unsprung_mass_(1.0 / params.unsprung_mass_kg) {
  Validate(params);
  Validate(physics);
}

QuarterCarOutputs QuarterCar::Outputs(const State& x, const Road& road) const noexcept {
  QuarterCarOutputs out;
  out.deflection_m = x[kBody] - x[kWheel];
  out.rsd = out.deflection_m / p_.stroke_limit_m;
  const double dynamic = p_.tire_stiffness_N_per_m * (x[kWheel] - road.z_m) +
                         p_.tire_damping_Ns_per_m * (x[kWheelRate] - road.zdot_m_per_s);
  out.tire_force_N = ContactTireForce(physics_, dynamic, static_load_N_);
  out.rtf = out.tire_force_N / static_load_N_;
  out.airborne = IsAirborne(physics_, dynamic, static_load_N_);
  if (physics_.end_stops != EndStops::kNone) {
    out.stop_N =
        EndStopForce(physics_, out.deflection_m, x[kBodyRate] - x[kWheelRate], p_.stroke_limit_m);
  }
  return out;
}

QuarterCar::Matrix QuarterCar::MassMatrix() const {
  Matrix m;
  m << p_.sprung_mass_kg, 0.0, 0.0, p_.unsprung_mass_kg;
  return m;
}

// V = k_s (z_s - z_u)^2 / 2 + k_t z_u^2 / 2; the dissipation function likewise with c_s, c_t.
QuarterCar::Matrix QuarterCar::DampingMatrix() const {
  const double cs = p_.damper_Ns_per_m, ct = p_.tire_damping_Ns_per_m;
  Matrix c;
  c << cs, -cs, -cs, cs + ct;
  return c;
}

QuarterCar::Matrix QuarterCar::StiffnessMatrix() const {
  const double ks = p_.spring_N_per_m, kt = p_.tire_stiffness_N_per_m;
  Matrix k;
  k << ks, -ks, -ks, ks + kt;
  return k;
}

double QuarterCar::MechanicalEnergy(const State& x) const noexcept {
  const double deflection = x[kBody] - x[kWheel];
  return 0.5 * p_.sprung_mass_kg * x[kBodyRate] * x[kBodyRate] +
         0.5 * p_.unsprung_mass_kg * x[kWheelRate] * x[kWheelRate] +
         0.5 * p_.spring_N_per_m * deflection * deflection +
         0.5 * p_.tire_stiffness_N_per_m * x[kWheel] * x[kWheel];
}

}  // namespace suspsim
