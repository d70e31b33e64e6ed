#include "suspsim/vehicle/half_car.h"
#include "base/require.h"
#include "suspsim/vehicle/detail/fast_sincos.h"
#include "suspsim/vehicle/detail/half_car_inline.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace suspsim {
namespace {

using detail::RequireNonNegative;
using detail::RequirePositive;

}  // namespace

void Validate(const HalfCarParams& p) {
  RequirePositive(p.sprung_mass_kg, "sprung_mass_kg");
  RequirePositive(p.pitch_inertia_kg_m2, "pitch_inertia_kg_m2");
  RequirePositive(p.unsprung_mass_front_kg, "unsprung_mass_front_kg");
  RequirePositive(p.unsprung_mass_rear_kg, "unsprung_mass_rear_kg");
  RequirePositive(p.spring_front_N_per_m, "spring_front_N_per_m");
  RequirePositive(p.spring_rear_N_per_m, "spring_rear_N_per_m");
  RequireNonNegative(p.damper_front_Ns_per_m, "damper_front_Ns_per_m");
  RequireNonNegative(p.damper_rear_Ns_per_m, "damper_rear_Ns_per_m");
  RequirePositive(p.tire_stiffness_front_N_per_m, "tire_stiffness_front_N_per_m");
  RequirePositive(p.tire_stiffness_rear_N_per_m, "tire_stiffness_rear_N_per_m");
  RequireNonNegative(p.tire_damping_front_Ns_per_m, "tire_damping_front_Ns_per_m");
  RequireNonNegative(p.tire_damping_rear_Ns_per_m, "tire_damping_rear_Ns_per_m");
  RequirePositive(p.cg_to_front_axle_m, "cg_to_front_axle_m");
  RequirePositive(p.cg_to_rear_axle_m, "cg_to_rear_axle_m");
  RequirePositive(p.stroke_limit_m, "stroke_limit_m");
  RequirePositive(p.gravity_m_per_s2, "gravity_m_per_s2");
}

SuspensionForces CalcSuspensionForces(const HalfCarParams& p, const HalfCarState& x) noexcept {
  return detail::SuspensionForcesOf(p, x);
}

BodyLoads CalcSuspensionBodyLoads(const HalfCarParams& p, const HalfCarState& x) noexcept {
  return detail::SuspensionBodyLoadsOf(p, x);
}

HalfCarState CalcDerivatives(const HalfCarParams& p, MomentArms arms, const HalfCarState& x,
                             const RoadInput& road, const WheelForces& applied) noexcept {
  return detail::DerivativesOf(p, arms, x, road, applied);
}

WheelForces StaticWheelLoads(const HalfCarParams& p) noexcept {
  const double wheelbase = p.cg_to_front_axle_m + p.cg_to_rear_axle_m;
  const double g = p.gravity_m_per_s2;
  return {.front_N =
              (p.sprung_mass_kg * p.cg_to_rear_axle_m / wheelbase + p.unsprung_mass_front_kg) * g,
          .rear_N =
              (p.sprung_mass_kg * p.cg_to_front_axle_m / wheelbase + p.unsprung_mass_rear_kg) * g};
}

HalfCarOutputs CalcOutputs(const HalfCarParams& p, const HalfCarState& x,
                           const RoadInput& road) noexcept {
  HalfCarOutputs out;
  out.suspension = CalcSuspensionForces(p, x);
  out.rsd_front = out.suspension.deflection_front_m / p.stroke_limit_m;
  out.rsd_rear = out.suspension.deflection_rear_m / p.stroke_limit_m;
  out.tire_front_N = p.tire_stiffness_front_N_per_m * (x[kZuf] - road.z_front_m) +
                     p.tire_damping_front_Ns_per_m * (x[kZufDot] - road.zdot_front_m_per_s);
  out.tire_rear_N = p.tire_stiffness_rear_N_per_m * (x[kZur] - road.z_rear_m) +
                    p.tire_damping_rear_Ns_per_m * (x[kZurDot] - road.zdot_rear_m_per_s);
  const double total_weight_N =
      (p.sprung_mass_kg + p.unsprung_mass_front_kg + p.unsprung_mass_rear_kg) * p.gravity_m_per_s2;
  out.rtf_sum = (out.tire_front_N + out.tire_rear_N) / total_weight_N;  // eq. (13)
  const WheelForces static_load = StaticWheelLoads(p);                  // errata E7
  out.rtf_front = out.tire_front_N / static_load.front_N;
  out.rtf_rear = out.tire_rear_N / static_load.rear_N;
  return out;
}

double MechanicalEnergy(const HalfCarParams& p, const HalfCarState& x) noexcept {
  const SuspensionForces s = CalcSuspensionForces(p, x);
  const double kinetic = 0.5 * (p.sprung_mass_kg * x[kZsDot] * x[kZsDot] +
                                p.pitch_inertia_kg_m2 * x[kPitchDot] * x[kPitchDot] +
                                p.unsprung_mass_front_kg * x[kZufDot] * x[kZufDot] +
                                p.unsprung_mass_rear_kg * x[kZurDot] * x[kZurDot]);
  const double potential =
      0.5 * (p.spring_front_N_per_m * s.deflection_front_m * s.deflection_front_m +
             p.spring_rear_N_per_m * s.deflection_rear_m * s.deflection_rear_m +
             p.tire_stiffness_front_N_per_m * x[kZuf] * x[kZuf] +
             p.tire_stiffness_rear_N_per_m * x[kZur] * x[kZur]);
  return kinetic + potential;
}

}  // namespace suspsim
