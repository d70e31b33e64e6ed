#pragma once
/// @file half_car_inline.h
/// Implementation detail (not part of the API): the plant's right-hand side, the suspension forces
/// (E1/E2 geometry) and their loads on the body, inline, for what needs them at every Runge-Kutta
/// stage: the simulator's closed loop (true parameters) and the controllers' control steps (nominal
/// ones). CalcDerivatives, CalcSuspensionForces and CalcSuspensionBodyLoads of half_car.h are
/// these, out of line.

#include "suspsim/vehicle/detail/fast_sincos.h"
#include "suspsim/vehicle/half_car.h"
#include "suspsim/vehicle/plant_physics.h"

namespace suspsim::detail {

/// The suspension deflection rates (m/s) of E2, given cos(psi): the exact time derivatives of
/// delta_f = z_s - c sin(psi) - z_uf and delta_r = z_s + d sin(psi) - z_ur.
struct DeflectionRates {
  double front;
  double rear;
};
[[gnu::always_inline]] inline DeflectionRates DeflectionRatesOf(const HalfCarParams& p,
                                                                const HalfCarState& x,
                                                                double cos_pitch) noexcept {
  return {.front = x[kZsDot] - p.cg_to_front_axle_m * cos_pitch * x[kPitchDot] - x[kZufDot],
          .rear = x[kZsDot] + p.cg_to_rear_axle_m * cos_pitch * x[kPitchDot] - x[kZurDot]};
}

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
  const DeflectionRates rate = DeflectionRatesOf(p, x, c);
  out.front_N =
      p.spring_front_N_per_m * out.deflection_front_m + p.damper_front_Ns_per_m * rate.front;
  out.rear_N = p.spring_rear_N_per_m * out.deflection_rear_m + p.damper_rear_Ns_per_m * rate.rear;
  return out;
}

/// CalcSuspensionBodyLoads: SF and M_s with eq. (1)'s constant arms.
[[gnu::always_inline]] inline BodyLoads SuspensionBodyLoadsOf(const HalfCarParams& p,
                                                              const HalfCarState& x) noexcept {
  const SuspensionForces f = SuspensionForcesOf(p, x);
  return {.heave_N = f.front_N + f.rear_N,
          .pitch_Nm = p.cg_to_front_axle_m * f.front_N - p.cg_to_rear_axle_m * f.rear_N};
}

/// The dynamic tire forces (N, positive = load taken off the tire; text after eq. 2).
struct TireForces {
  double front_N;
  double rear_N;
};
[[gnu::always_inline]] inline TireForces TireForcesOf(const HalfCarParams& p, const HalfCarState& x,
                                                      const RoadInput& road) noexcept {
  return {.front_N = p.tire_stiffness_front_N_per_m * (x[kZuf] - road.z_front_m) +
                     p.tire_damping_front_Ns_per_m * (x[kZufDot] - road.zdot_front_m_per_s),
          .rear_N = p.tire_stiffness_rear_N_per_m * (x[kZur] - road.z_rear_m) +
                    p.tire_damping_rear_Ns_per_m * (x[kZurDot] - road.zdot_rear_m_per_s)};
}

/// Eq. (3) from the forces between the bodies: the suspension force of each axle (N, positive
/// pulls the body down) and the tire forces.
[[gnu::always_inline]] inline HalfCarState AssembleDerivatives(
    const HalfCarParams& p, MomentArms arms, const HalfCarState& x, const WheelForces& applied,
    double susp_front_N, double susp_rear_N, const TireForces& tire) noexcept {
  const VirtualForces body =
      CombineForces(applied, p.cg_to_front_axle_m, p.cg_to_rear_axle_m);  // eq. (2)

  // Pitch moment of suspension and actuators; eq. (1) uses constant arms, the exact
  // virtual-work arms carry cos(psi) on every body-side force.
  double moment =
      body.pitch_Nm + p.cg_to_front_axle_m * susp_front_N - p.cg_to_rear_axle_m * susp_rear_N;
  if (arms == MomentArms::kExactCos) moment *= SinCos(x[kPitch]).cos;

  HalfCarState dx;
  dx[kZs] = x[kZsDot];
  dx[kZsDot] = (body.heave_N - susp_front_N - susp_rear_N) / p.sprung_mass_kg;
  dx[kPitch] = x[kPitchDot];
  dx[kPitchDot] = moment / p.pitch_inertia_kg_m2;
  dx[kZuf] = x[kZufDot];
  dx[kZufDot] = (-applied.front_N - tire.front_N + susp_front_N) / p.unsprung_mass_front_kg;
  dx[kZur] = x[kZurDot];
  dx[kZurDot] = (-applied.rear_N - tire.rear_N + susp_rear_N) / p.unsprung_mass_rear_kg;
  return dx;
}

/// CalcDerivatives: eq. (3).
[[gnu::always_inline]] inline HalfCarState DerivativesOf(const HalfCarParams& p, MomentArms arms,
                                                         const HalfCarState& x,
                                                         const RoadInput& road,
                                                         const WheelForces& applied) noexcept {
  const SuspensionForces susp = SuspensionForcesOf(p, x);
  return AssembleDerivatives(p, arms, x, applied, susp.front_N, susp.rear_N,
                             TireForcesOf(p, x, road));
}

/// What the end stops and the tire contact add at one state: the stop force of each axle (N,
/// positive pulls the body down) and the tire forces the road takes (N, positive = load taken
/// off the tire; with unilateral contact at most the static load).
struct PhysicalForces {
  double stop_front_N{};
  double stop_rear_N{};
  TireForces tire{};
};

[[gnu::always_inline]] inline PhysicalForces PhysicalForcesOf(
    const HalfCarParams& p, const PlantPhysics& physics, const WheelForces& static_load,
    const HalfCarState& x, const SuspensionForces& susp, const RoadInput& road) noexcept {
  PhysicalForces f;
  if (physics.end_stops != EndStops::kNone) {
    const DeflectionRates rate = DeflectionRatesOf(p, x, SinCos(x[kPitch]).cos);
    f.stop_front_N = EndStopForce(physics, susp.deflection_front_m, rate.front, p.stroke_limit_m);
    f.stop_rear_N = EndStopForce(physics, susp.deflection_rear_m, rate.rear, p.stroke_limit_m);
  }
  const TireForces dynamic = TireForcesOf(p, x, road);
  f.tire = {.front_N = ContactTireForce(physics, dynamic.front_N, static_load.front_N),
            .rear_N = ContactTireForce(physics, dynamic.rear_N, static_load.rear_N)};
  return f;
}

/// Eq. (3) with the end stops beside the suspension forces and the tires' unilateral contact
/// (PlantPhysics); with neither, DerivativesOf.
[[gnu::always_inline]] inline HalfCarState PhysicalDerivativesOf(
    const HalfCarParams& p, const PlantPhysics& physics, const WheelForces& static_load,
    MomentArms arms, const HalfCarState& x, const RoadInput& road,
    const WheelForces& applied) noexcept {
  const SuspensionForces susp = SuspensionForcesOf(p, x);
  const PhysicalForces extra = PhysicalForcesOf(p, physics, static_load, x, susp, road);
  return AssembleDerivatives(p, arms, x, applied, susp.front_N + extra.stop_front_N,
                             susp.rear_N + extra.stop_rear_N, extra.tire);
}

}  // namespace suspsim::detail
