#pragma once
/// @file half_car_inline.h
/// Implementation detail (not part of the API): the plant's right-hand side, the suspension forces
/// (E1/E2 geometry) and their loads on the body, inline, for what needs them at every Runge-Kutta
/// stage: the simulator's closed loop (true parameters) and the controllers' control steps (nominal
/// ones). CalcDerivatives, CalcSuspensionForces and CalcSuspensionBodyLoads of half_car.h are
/// these, out of line.

#include "suspsim/model/detail/fast_sincos.h"
#include "suspsim/model/half_car.h"

namespace suspsim::detail {

/// CalcSuspensionForces.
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

/// CalcSuspensionBodyLoads: SF and M_s with eq. (1)'s constant arms.
[[gnu::always_inline]] inline BodyLoads SuspensionBodyLoadsOf(const HalfCarParams& p,
                                                              const HalfCarState& x) noexcept {
  const SuspensionForces f = SuspensionForcesOf(p, x);
  return {.heave_N = f.front_N + f.rear_N,
          .pitch_Nm = p.cg_to_front_axle_m * f.front_N - p.cg_to_rear_axle_m * f.rear_N};
}

/// CalcDerivatives: eq. (3).
[[gnu::always_inline]] inline HalfCarState DerivativesOf(const HalfCarParams& p, MomentArms arms,
                                                         const HalfCarState& x,
                                                         const RoadInput& road,
                                                         const WheelForces& applied) noexcept {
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
  if (arms == MomentArms::kExactCos) moment *= SinCos(x[kPitch]).cos;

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

}  // namespace suspsim::detail
