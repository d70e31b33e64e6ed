#pragma once
/// @file plant_physics.h
/// What a real car adds to the paper's linear half car, all off by default (and in the `paper`
/// scenario): tires that push and never pull (a wheel leaves the road when its dynamic tire
/// force would exceed its static load), progressive end stops beyond the suspension stroke, and
/// the limits beyond which a run is physically meaningless and stops (Termination
/// kPhysicallyInvalid) instead of reporting a car 10 km off its equilibrium as a result.

#include <cmath>

namespace suspsim {

/// How the tires touch the road.
enum class TireContact {
  kBilateral,   ///< eq. (3): a linear spring-damper that pulls as well as pushes (the paper)
  kUnilateral,  ///< the total tire force (static load minus the dynamic force) is clipped at 0
};

/// What stops the suspension beyond its stroke limit z_M (bump and rebound alike).
enum class EndStops {
  kNone,         ///< no stop: the deflection is unlimited (the paper)
  kProgressive,  ///< an elastomer stop: F = k e + k3 e^3 + c e_dot over the excess e = |d| - z_M
};

struct PlantPhysics {
  TireContact tire{TireContact::kBilateral};
  EndStops end_stops{EndStops::kNone};
  /// The stop's stiffness at contact, its cubic stiffening and its damping while engaged:
  /// 5 kN at 20 mm into the stop, 34 kN at 40 mm (assumed: docs/model.md, section 2).
  double end_stop_stiffness_N_per_m{5.0e4};
  double end_stop_cubic_N_per_m3{5.0e8};
  double end_stop_damping_Ns_per_m{1.0e3};
  /// With no end stops, a run whose |suspension deflection| exceeds this many stroke limits
  /// stops as physically invalid; 0: no limit.
  double validity_deflection_factor{2.0};
  /// A run whose |actuator force| (what reaches the plant) exceeds this stops as physically
  /// invalid, N; 0: no limit.
  double validity_force_N{1.0e6};
  bool operator==(const PlantPhysics&) const = default;
  /// Whether the right-hand side differs from eq. (3).
  bool changes_dynamics() const noexcept {
    return tire == TireContact::kUnilateral || end_stops != EndStops::kNone;
  }
};

/// Throws ValidationError (keys of the `plant` table) unless every number is finite and >= 0.
void Validate(const PlantPhysics& physics);

/// The end stop's force on one axle (N, positive pulls the body down, like the suspension's),
/// for a deflection d (m) and its rate (m/s) against the stroke limit z_M (m); 0 within the
/// stroke. At the limit the stop force is continuous (0) and its damping starts.
[[gnu::always_inline]] inline double EndStopForce(const PlantPhysics& p, double deflection_m,
                                                  double rate_m_per_s,
                                                  double stroke_limit_m) noexcept {
  const double excess = std::abs(deflection_m) - stroke_limit_m;
  if (excess <= 0.0) return 0.0;
  const double spring =
      p.end_stop_stiffness_N_per_m * excess + p.end_stop_cubic_N_per_m3 * excess * excess * excess;
  return std::copysign(spring, deflection_m) + p.end_stop_damping_Ns_per_m * rate_m_per_s;
}

/// The dynamic tire force the road can take (N, positive = load taken off the tire): with
/// unilateral contact at most the static load, so that the contact force never pulls.
[[gnu::always_inline]] inline double ContactTireForce(const PlantPhysics& p, double dynamic_N,
                                                      double static_load_N) noexcept {
  return p.tire == TireContact::kUnilateral ? std::fmin(dynamic_N, static_load_N) : dynamic_N;
}

/// Whether a tire is off the road: with unilateral contact, a dynamic force (N, positive = load
/// taken off) that reaches the static load; a bilateral tire never leaves it.
[[gnu::always_inline]] inline bool IsAirborne(const PlantPhysics& p, double dynamic_N,
                                              double static_load_N) noexcept {
  return p.tire == TireContact::kUnilateral && dynamic_N >= static_load_N;
}

}  // namespace suspsim
