#include "suspsim/gain_overrides.h"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace suspsim {
namespace {

struct GainRef {
  std::string_view name;
  double* value;
};

std::vector<GainRef> Gains(ControllerConfig& c) {
  switch (c.kind) {
    case ControllerKind::kPassive: return {};
    case ControllerKind::kBackstepping:
      return {{"k1", &c.backstepping.k1_per_s}, {"k2", &c.backstepping.k2_per_s}};
    case ControllerKind::kBacksteppingPpf:
      return {{"k1", &c.backstepping_ppf.k1_per_s}, {"k2", &c.backstepping_ppf.k2_per_s}};
    case ControllerKind::kAfppfPrinted:
    case ControllerKind::kAfppf:
      return {{"k1", &c.afppf.k1},
              {"k2", &c.afppf.k2},
              {"kappa1", &c.afppf.kappa1_per_s},
              {"kappa2", &c.afppf.kappa2_per_s},
              {"zeta_v", &c.afppf.zeta_v},
              {"rho_v", &c.afppf.rho_v},
              {"zeta_psi", &c.afppf.zeta_psi},
              {"rho_psi", &c.afppf.rho_psi}};
    case ControllerKind::kAfppfFtc:
      return {{"k1", &c.afppf_ftc.k1_per_s},
              {"k2", &c.afppf_ftc.k2_per_s},
              {"omega_b_heave", &c.afppf_ftc.barrier_rate_heave_per_s},
              {"omega_b_pitch", &c.afppf_ftc.barrier_rate_pitch_per_s},
              {"omega_o", &c.afppf_ftc.observer_bandwidth_per_s},
              {"gamma_f_heave", &c.afppf_ftc.fuzzy_rate_heave_per_s2},
              {"gamma_f_pitch", &c.afppf_ftc.fuzzy_rate_pitch_per_s2},
              {"sigma_f", &c.afppf_ftc.fuzzy_leakage_per_s},
              {"omega_x", &c.afppf_ftc.fuzzy_rate_scale_per_s},
              {"gamma_mu_heave", &c.afppf_ftc.mu_rate_heave},
              {"gamma_mu_pitch", &c.afppf_ftc.mu_rate_pitch},
              {"gamma_phi_heave", &c.afppf_ftc.bias_rate_heave},
              {"gamma_phi_pitch", &c.afppf_ftc.bias_rate_pitch},
              {"mu_min", &c.afppf_ftc.mu_min}};
  }
  return {};
}

}  // namespace

std::vector<std::string_view> GainNames(ControllerKind kind) {
  ControllerConfig c;
  c.kind = kind;
  std::vector<std::string_view> names;
  for (const GainRef& g : Gains(c)) names.push_back(g.name);
  return names;
}

void SetGain(ControllerConfig& config, std::string_view name, double value) {
  for (const GainRef& g : Gains(config)) {
    if (g.name == name) {
      *g.value = value;
      return;
    }
  }
  const auto names = GainNames(config.kind);
  throw std::invalid_argument(
      fmt::format("gain '{}' is not a gain of controller '{}': allowed are {}", name,
                  ControllerName(config.kind),
                  names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", "))));
}

void ApplyGainOverride(ControllerConfig& config, std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw std::invalid_argument(
        fmt::format("--gain '{}': expected NAME=VALUE, e.g. k1=40", assignment));
  }
  const std::string_view name = assignment.substr(0, eq);
  const std::string text(assignment.substr(eq + 1));
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value)) {
    throw std::invalid_argument(
        fmt::format("--gain '{}': '{}' is not a finite number", assignment, text));
  }
  SetGain(config, name, value);
}

}  // namespace suspsim
