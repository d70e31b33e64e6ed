#include "suspsim/half_car.h"
#include "fast_sincos.h"
#include "require.h"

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

namespace {

/// CalcSuspensionForces, inlined into the right-hand side (which needs it at every stage).
[[gnu::always_inline]] inline SuspensionForces SuspensionForcesOf(const HalfCarParams& p,
                                                                  const HalfCarState& x) noexcept {
  // E1/E2: psi > 0 lowers the front; the body point over the front axle is z_s - c sin(psi),
  // over the rear axle z_s + d sin(psi); the damper rates are their exact time derivatives.
  // sin and cos together by the fdlibm kernels (fast_sincos.h): a pitch angle is within pi/4
  const detail::SinCosValue pitch = detail::SinCos(x[kPitch]);
  const double s = pitch.sin;
  const double c = pitch.cos;
  const double a = p.cg_to_front_axle_m;
  const double b = p.cg_to_rear_axle_m;
  SuspensionForces out;
  out.deflection_front_m = x[kZs] - a * s - x[kZuf];
  out.deflection_rear_m = x[kZs] + b * s - x[kZur];
  const double rate_front = x[kZsDot] - a * c * x[kPitchDot] - x[kZufDot];
  const double rate_rear = x[kZsDot] + b * c * x[kPitchDot] - x[kZurDot];
  out.front_N =
      p.spring_front_N_per_m * out.deflection_front_m + p.damper_front_Ns_per_m * rate_front;
  out.rear_N = p.spring_rear_N_per_m * out.deflection_rear_m + p.damper_rear_Ns_per_m * rate_rear;
  return out;
}

}  // namespace

SuspensionForces CalcSuspensionForces(const HalfCarParams& p, const HalfCarState& x) noexcept {
  return SuspensionForcesOf(p, x);
}

BodyLoads CalcSuspensionBodyLoads(const HalfCarParams& p, const HalfCarState& x) noexcept {
  const SuspensionForces f = SuspensionForcesOf(p, x);
  return {.heave_N = f.front_N + f.rear_N,
          .pitch_Nm = p.cg_to_front_axle_m * f.front_N - p.cg_to_rear_axle_m * f.rear_N};
}

HalfCarState CalcDerivatives(const HalfCarParams& p, MomentArms arms, const HalfCarState& x,
                             const RoadInput& road, const WheelForces& applied) noexcept {
  const SuspensionForces susp = SuspensionForcesOf(p, x);
  const double tire_front = p.tire_stiffness_front_N_per_m * (x[kZuf] - road.z_front_m) +
                            p.tire_damping_front_Ns_per_m * (x[kZufDot] - road.zdot_front_m_per_s);
  const double tire_rear = p.tire_stiffness_rear_N_per_m * (x[kZur] - road.z_rear_m) +
                           p.tire_damping_rear_Ns_per_m * (x[kZurDot] - road.zdot_rear_m_per_s);
  const VirtualForces body =
      CombineForces(applied, p.cg_to_front_axle_m, p.cg_to_rear_axle_m);  // eq. (2)

  // Pitch moment of suspension and actuators; eq. (1) uses constant arms, the exact
  // virtual-work arms carry cos(psi) on every body-side force.
  double moment =
      body.pitch_Nm + p.cg_to_front_axle_m * susp.front_N - p.cg_to_rear_axle_m * susp.rear_N;
  if (arms == MomentArms::kExactCos) moment *= detail::SinCos(x[kPitch]).cos;

  HalfCarState dx;
  dx[kZs] = x[kZsDot];
  dx[kZsDot] = (body.heave_N - susp.front_N - susp.rear_N) / p.sprung_mass_kg;
  dx[kPitch] = x[kPitchDot];
  dx[kPitchDot] = moment / p.pitch_inertia_kg_m2;
  dx[kZuf] = x[kZufDot];
  dx[kZufDot] = (-applied.front_N - tire_front + susp.front_N) / p.unsprung_mass_front_kg;
  dx[kZur] = x[kZurDot];
  dx[kZurDot] = (-applied.rear_N - tire_rear + susp.rear_N) / p.unsprung_mass_rear_kg;
  return dx;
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
