#pragma once
/// @file half_car.h
/// The 8-state half-car of the seed paper, eqs. (1)-(3), with the corrected geometry of
/// errata E1/E2: the front axle is at distance c ahead of the centre of gravity, the rear at d
/// behind it, and psi > 0 lowers the front. Motion is about the static equilibrium (no gravity).

#include <array>
#include <string>
#include <string_view>

namespace suspsim {

/// Layout of the plant state (eq. 3): x1..x8 of the paper.
enum HalfCarIndex : int {
  kZs = 0,        ///< sprung-mass heave z_s, m (positive up)
  kZsDot = 1,     ///< heave velocity, m/s
  kPitch = 2,     ///< pitch angle psi, rad (positive lowers the front)
  kPitchDot = 3,  ///< pitch rate, rad/s
  kZuf = 4,       ///< front unsprung-mass displacement z_uf, m
  kZufDot = 5,    ///< m/s
  kZur = 6,       ///< rear unsprung-mass displacement z_ur, m
  kZurDot = 7,    ///< m/s
  kNumHalfCarStates = 8
};
using HalfCarState = std::array<double, kNumHalfCarStates>;

/// The states' names with their units, in HalfCarIndex order: the keys of `initial_state` and
/// `sensors.noise_std` in a scenario file and the trajectory CSV's column names.
inline constexpr std::array<std::string_view, kNumHalfCarStates> kStateKeys{
    "z_s_m",  "z_s_dot_m_per_s",  "psi_rad", "psi_dot_rad_per_s",
    "z_uf_m", "z_uf_dot_m_per_s", "z_ur_m",  "z_ur_dot_m_per_s"};

/// How the pitch moment arms are modelled (errata E2).
enum class MomentArms {
  kConstant,  ///< eq. (1): constant arms c and d (energy-consistent to first order in psi)
  kExactCos,  ///< virtual-work arms c cos(psi), d cos(psi); conserves energy exactly
};

/// Physical parameters of the half-car (Table 1). Aggregate; defaults are the paper's nominal.
struct HalfCarParams {
  double sprung_mass_kg{1200.0};                  ///< m_s (body plus passengers)
  double pitch_inertia_kg_m2{600.0};              ///< I
  double unsprung_mass_front_kg{100.0};           ///< m_uf
  double unsprung_mass_rear_kg{100.0};            ///< m_ur
  double spring_front_N_per_m{15000.0};           ///< k_sf
  double spring_rear_N_per_m{15000.0};            ///< k_sr
  double damper_front_Ns_per_m{1500.0};           ///< c_df
  double damper_rear_Ns_per_m{1500.0};            ///< c_dr
  double tire_stiffness_front_N_per_m{150000.0};  ///< k_tf
  double tire_stiffness_rear_N_per_m{200000.0};   ///< k_tr
  double tire_damping_front_Ns_per_m{1100.0};     ///< c_tf
  double tire_damping_rear_Ns_per_m{1200.0};      ///< c_tr
  double cg_to_front_axle_m{1.2};                 ///< c
  double cg_to_rear_axle_m{1.5};                  ///< d
  double stroke_limit_m{0.3};     ///< z_M of eq. (12) (assumed; the paper gives none)
  double gravity_m_per_s2{9.81};  ///< g of eq. (13); used only for the RTF normalisation

  bool operator==(const HalfCarParams&) const = default;
};

/// Throws std::invalid_argument naming the field, its value and the allowed range when a mass,
/// inertia, stiffness, length or g is not finite and positive, or a damping is negative or not
/// finite. Called once, at the boundary.
void Validate(const HalfCarParams& params);

/// Road heights and exact vertical velocities under the front and rear tires.
struct RoadInput {
  double z_front_m{};
  double z_rear_m{};
  double zdot_front_m_per_s{};
  double zdot_rear_m_per_s{};
};

/// Virtual control channels of eq. (2): heave force F_v and pitch moment F_psi.
struct VirtualForces {
  double heave_N{};   ///< F_v
  double pitch_Nm{};  ///< F_psi
};

/// Physical actuator forces between body and wheels, positive pushes the body up (eq. 2).
struct WheelForces {
  double front_N{};  ///< F_uf
  double rear_N{};   ///< F_ur
};

/// Eq. (42): the front/rear split that realises F_v and F_psi. Inverse of CombineForces.
/// (Inline, like CombineForces: both run at every stage of the closed loop.)
inline WheelForces SplitForces(const VirtualForces& virtual_forces, double c_m,
                               double d_m) noexcept {
  const double wheelbase = c_m + d_m;
  return {.front_N = (d_m * virtual_forces.heave_N - virtual_forces.pitch_Nm) / wheelbase,
          .rear_N = (c_m * virtual_forces.heave_N + virtual_forces.pitch_Nm) / wheelbase};
}
/// Eq. (2): F_v = F_uf + F_ur, F_psi = d F_ur - c F_uf.
inline VirtualForces CombineForces(const WheelForces& wheel_forces, double c_m,
                                   double d_m) noexcept {
  return {.heave_N = wheel_forces.front_N + wheel_forces.rear_N,
          .pitch_Nm = d_m * wheel_forces.rear_N - c_m * wheel_forces.front_N};
}

/// Suspension forces (E1/E2 geometry), each positive when it pulls the body down.
struct SuspensionForces {
  double deflection_front_m{};  ///< z_s - c sin(psi) - z_uf
  double deflection_rear_m{};   ///< z_s + d sin(psi) - z_ur
  double front_N{};             ///< F_sf + F_df
  double rear_N{};              ///< F_sr + F_dr
};
SuspensionForces CalcSuspensionForces(const HalfCarParams& p, const HalfCarState& x) noexcept;

/// SF = F_sf + F_df + F_sr + F_dr (N) and M_s = c(F_sf + F_df) - d(F_sr + F_dr) (N m), the
/// suspension's heave force and pitch moment on the body with eq. (1)'s constant arms. These are
/// what every controller computes from its nominal parameters.
struct BodyLoads {
  double heave_N{};
  double pitch_Nm{};
};
BodyLoads CalcSuspensionBodyLoads(const HalfCarParams& p, const HalfCarState& x) noexcept;

/// Time derivative of the plant state, eq. (3), with the applied actuator forces.
HalfCarState CalcDerivatives(const HalfCarParams& p, MomentArms arms, const HalfCarState& x,
                             const RoadInput& road, const WheelForces& applied) noexcept;

/// Derived outputs for logging and metrics, computed with the parameters given (true ones).
struct HalfCarOutputs {
  SuspensionForces suspension;
  double rsd_front{};     ///< deflection_front / z_M (errata E6)
  double rsd_rear{};      ///< deflection_rear / z_M
  double tire_front_N{};  ///< F_tf + F_cf, positive = load taken off the tire
  double tire_rear_N{};   ///< F_tr + F_cr
  double rtf_sum{};       ///< eq. (13), as printed: sum over axles / total weight
  double rtf_front{};     ///< (F_tf + F_cf) / static front wheel load (errata E7)
  double rtf_rear{};      ///< (F_tr + F_cr) / static rear wheel load
};
HalfCarOutputs CalcOutputs(const HalfCarParams& p, const HalfCarState& x,
                           const RoadInput& road) noexcept;

/// Static wheel loads (N) with the given masses: m_s d/(c+d) g + m_uf g, m_s c/(c+d) g + m_ur g.
WheelForces StaticWheelLoads(const HalfCarParams& p) noexcept;

/// Total mechanical energy (J) of the plant with zero road: kinetic + spring potential.
double MechanicalEnergy(const HalfCarParams& p, const HalfCarState& x) noexcept;

}  // namespace suspsim
