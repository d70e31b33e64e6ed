#include "c_api_convert.h"

#include <cstring>
#include <stdexcept>
#include <string>

namespace suspsim::c_api {
namespace {

// The C structs mirror aggregates of doubles; a field added on one side only changes the size.
static_assert(sizeof(suspsim_half_car_params) == sizeof(HalfCarParams));
static_assert(sizeof(suspsim_envelope) == sizeof(PerformanceEnvelope));
static_assert(sizeof(suspsim_backstepping_gains) == sizeof(BacksteppingGains));
static_assert(sizeof(suspsim_back_ppf_gains) == sizeof(BacksteppingPpfGains));
static_assert(sizeof(suspsim_afppf_gains) == sizeof(AdaptiveFuzzyPpfGains));
static_assert(sizeof(suspsim_afppf_ftc_gains) == sizeof(AfppfFtcGains));

PerformanceEnvelope ToCpp(const suspsim_envelope& e) noexcept {
  return {{e.delta_0, e.delta_inf, e.rate_per_s}, e.beta_lower, e.beta_upper, e.eta_clamp_fraction};
}
suspsim_envelope ToC(const PerformanceEnvelope& e) noexcept {
  return {e.delta.delta_0, e.delta.delta_inf, e.delta.rate_per_s,
          e.beta_lower,    e.beta_upper,      e.eta_clamp_fraction};
}

}  // namespace

HalfCarParams ToCpp(const suspsim_half_car_params& p) noexcept {
  return {p.sprung_mass_kg,
          p.pitch_inertia_kg_m2,
          p.unsprung_mass_front_kg,
          p.unsprung_mass_rear_kg,
          p.spring_front_N_per_m,
          p.spring_rear_N_per_m,
          p.damper_front_Ns_per_m,
          p.damper_rear_Ns_per_m,
          p.tire_stiffness_front_N_per_m,
          p.tire_stiffness_rear_N_per_m,
          p.tire_damping_front_Ns_per_m,
          p.tire_damping_rear_Ns_per_m,
          p.cg_to_front_axle_m,
          p.cg_to_rear_axle_m,
          p.stroke_limit_m,
          p.gravity_m_per_s2};
}

suspsim_half_car_params ToC(const HalfCarParams& p) noexcept {
  return {p.sprung_mass_kg,
          p.pitch_inertia_kg_m2,
          p.unsprung_mass_front_kg,
          p.unsprung_mass_rear_kg,
          p.spring_front_N_per_m,
          p.spring_rear_N_per_m,
          p.damper_front_Ns_per_m,
          p.damper_rear_Ns_per_m,
          p.tire_stiffness_front_N_per_m,
          p.tire_stiffness_rear_N_per_m,
          p.tire_damping_front_Ns_per_m,
          p.tire_damping_rear_Ns_per_m,
          p.cg_to_front_axle_m,
          p.cg_to_rear_axle_m,
          p.stroke_limit_m,
          p.gravity_m_per_s2};
}

ControllerConfig ToCpp(const suspsim_controller_config& c) {
  // Read the C enum as its integer: a C caller may pass any int, and loading an out-of-range
  // value through the C++ enum type would be undefined behaviour (UBSan flags it).
  int kind = 0;
  static_assert(sizeof(kind) == sizeof(c.kind));
  std::memcpy(&kind, &c.kind, sizeof(kind));
  if (kind < 0 || kind > static_cast<int>(ControllerKind::kAfppfFtc)) {
    throw std::invalid_argument("controller kind = " + std::to_string(kind) +
                                ": unknown; allowed: 0 (passive) .. 5 (afppf-ftc)");
  }
  ControllerConfig out;
  out.kind = static_cast<ControllerKind>(kind);
  out.backstepping = {c.backstepping.k1_per_s, c.backstepping.k2_per_s};
  out.backstepping_ppf = {c.back_ppf.k1_per_s, c.back_ppf.k2_per_s, ToCpp(c.back_ppf.heave),
                          ToCpp(c.back_ppf.pitch)};
  const suspsim_afppf_gains& a = c.afppf;
  out.afppf = {a.k1,    a.k2,       a.kappa1_per_s, a.kappa2_per_s, a.zeta_v,
               a.rho_v, a.zeta_psi, a.rho_psi,      ToCpp(a.heave), ToCpp(a.pitch)};
  const suspsim_afppf_ftc_gains& f = c.afppf_ftc;
  out.afppf_ftc = {f.k1_per_s,
                   f.k2_per_s,
                   f.barrier_rate_heave_per_s,
                   f.barrier_rate_pitch_per_s,
                   f.observer_bandwidth_per_s,
                   f.fuzzy_rate_heave_per_s2,
                   f.fuzzy_rate_pitch_per_s2,
                   f.fuzzy_leakage_per_s,
                   f.fuzzy_rate_scale_per_s,
                   f.mu_rate_heave,
                   f.mu_rate_pitch,
                   f.bias_rate_heave,
                   f.bias_rate_pitch,
                   f.mu_min,
                   ToCpp(f.heave),
                   ToCpp(f.pitch)};
  return out;
}

suspsim_controller_config ToC(const ControllerConfig& c) noexcept {
  suspsim_controller_config out{};
  out.kind = static_cast<suspsim_controller_kind>(static_cast<int>(c.kind));
  out.backstepping = {c.backstepping.k1_per_s, c.backstepping.k2_per_s};
  out.back_ppf = {c.backstepping_ppf.k1_per_s, c.backstepping_ppf.k2_per_s,
                  ToC(c.backstepping_ppf.heave), ToC(c.backstepping_ppf.pitch)};
  const AdaptiveFuzzyPpfGains& a = c.afppf;
  out.afppf = {a.k1,    a.k2,       a.kappa1_per_s, a.kappa2_per_s, a.zeta_v,
               a.rho_v, a.zeta_psi, a.rho_psi,      ToC(a.heave),   ToC(a.pitch)};
  const AfppfFtcGains& f = c.afppf_ftc;
  out.afppf_ftc = {f.k1_per_s,
                   f.k2_per_s,
                   f.barrier_rate_heave_per_s,
                   f.barrier_rate_pitch_per_s,
                   f.observer_bandwidth_per_s,
                   f.fuzzy_rate_heave_per_s2,
                   f.fuzzy_rate_pitch_per_s2,
                   f.fuzzy_leakage_per_s,
                   f.fuzzy_rate_scale_per_s,
                   f.mu_rate_heave,
                   f.mu_rate_pitch,
                   f.bias_rate_heave,
                   f.bias_rate_pitch,
                   f.mu_min,
                   ToC(f.heave),
                   ToC(f.pitch)};
  return out;
}

}  // namespace suspsim::c_api
