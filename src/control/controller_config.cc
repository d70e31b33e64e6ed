#include "suspsim/control/controller_config.h"

#include <fmt/format.h>

#include <array>
#include <stdexcept>
#include <string>

#include "suspsim/base/validation_error.h"

namespace suspsim {
namespace {

constexpr std::array<ControllerInfo, 11> kCatalogue{{
    {ControllerKind::kPassive, "passive", "no actuator: F_v* = F_psi* = 0, faults do not apply",
     false, ""},
    {ControllerKind::kBackstepping, "backstepping",
     "two-step backstepping on e = (z_s, psi), error poles -40.05 and -59.95 (errata C)", true,
     "backstepping"},
    {ControllerKind::kBacksteppingPpf, "back-ppf",
     "backstepping on the PPF-transformed error z of eq. (23) (errata C)", true, "back_ppf"},
    {ControllerKind::kAfppfPrinted, "afppf-printed",
     "the paper's adaptive fuzzy PPF law (30)-(31), (39)-(40) as printed, E3 fixed", true, "afppf"},
    {ControllerKind::kAfppf, "afppf",
     "the adaptive fuzzy PPF law re-derived with consistent units (errata C)", true, "afppf"},
    {ControllerKind::kAfppfFtc, "afppf-ftc",
     "fault-tolerant PPF backstepping with an observer of the lumped unknown force", true,
     "afppf_ftc"},
    {ControllerKind::kSkyhook, "skyhook",
     "skyhook damping per axle, F = -c_sky v_body (Karnopp et al. 1974)", true, "skyhook", false},
    {ControllerKind::kGroundhook, "groundhook",
     "groundhook damping per axle, F = c_ground v_wheel (Valasek et al. 1997)", true, "groundhook",
     false},
    {ControllerKind::kHybrid, "hybrid",
     "hybrid sky/groundhook per axle, F = -G (alpha v_body - (1 - alpha) v_wheel)", true, "hybrid",
     false},
    {ControllerKind::kLqr, "lqr",
     "linear-quadratic optimal state feedback on the nominal model (SLICOT SB02OD)", true, "lqr",
     false, true},
    {ControllerKind::kPlugin, "plugin",
     "your own law from a shared library (suspsim/plugin.h), [controller.plugin]", true, "plugin",
     false, true},
}};

}  // namespace

AnyController MakeController(const ControllerConfig& config, const HalfCarParams& nominal) {
  switch (config.kind) {
    case ControllerKind::kPassive: return Passive{};
    case ControllerKind::kBackstepping: return Backstepping(config.backstepping, nominal);
    case ControllerKind::kBacksteppingPpf: return BacksteppingPpf(config.backstepping_ppf, nominal);
    case ControllerKind::kAfppfPrinted:
      return AdaptiveFuzzyPpf(AfppfLaw::kPrinted, config.afppf, nominal);
    case ControllerKind::kAfppf:
      return AdaptiveFuzzyPpf(AfppfLaw::kConsistent, config.afppf, nominal);
    case ControllerKind::kAfppfFtc: return AfppfFtc(config.afppf_ftc, nominal);
    case ControllerKind::kSkyhook: return HookDamping(CoefficientsOf(config.skyhook), nominal);
    case ControllerKind::kGroundhook:
      return HookDamping(CoefficientsOf(config.groundhook), nominal);
    case ControllerKind::kHybrid: return HookDamping(CoefficientsOf(config.hybrid), nominal);
    case ControllerKind::kLqr: return Lqr(config.lqr, nominal);
    case ControllerKind::kPlugin:
      ValidateIn("controller.plugin", [&] { Validate(config.plugin); });
      return ExternalController(LoadPluginLaw(config.plugin, nominal), nominal);
  }
  throw std::invalid_argument(
      fmt::format("controller kind = {}: not a ControllerKind", static_cast<int>(config.kind)));
}

void Validate(const ControllerConfig& config) {
  // the tables' names in a scenario file (field_list.h)
  ValidateIn("backstepping", [&] { Validate(config.backstepping); });
  ValidateIn("back_ppf", [&] { Validate(config.backstepping_ppf); });
  ValidateIn("afppf", [&] { Validate(config.afppf); });
  ValidateIn("afppf_ftc", [&] { Validate(config.afppf_ftc); });
  ValidateIn("skyhook", [&] { Validate(config.skyhook); });
  ValidateIn("groundhook", [&] { Validate(config.groundhook); });
  ValidateIn("hybrid", [&] { Validate(config.hybrid); });
  ValidateIn("lqr", [&] { Validate(config.lqr); });
  if (config.kind == ControllerKind::kPlugin) {
    ValidateIn("plugin", [&] { Validate(config.plugin); });
  }
}

std::span<const ControllerInfo> ControllerCatalogue() noexcept { return kCatalogue; }

ControllerKind ParseControllerKind(std::string_view name) {
  std::string allowed;
  for (const ControllerInfo& info : kCatalogue) {
    if (info.name == name) return info.kind;
    if (!allowed.empty()) allowed += ", ";
    allowed += info.name;
  }
  throw std::invalid_argument(
      fmt::format("controller = '{}': unknown; allowed: {}", name, allowed));
}

bool DrivesActuators(ControllerKind kind) noexcept {
  for (const ControllerInfo& info : kCatalogue) {
    if (info.kind == kind) return info.drives_actuators;
  }
  return false;
}

bool ReadsRoadInput(ControllerKind kind) noexcept {
  for (const ControllerInfo& info : kCatalogue) {
    if (info.kind == kind) return info.reads_road;
  }
  return false;
}

std::string_view ControllerName(ControllerKind kind) noexcept {
  for (const ControllerInfo& info : kCatalogue) {
    if (info.kind == kind) return info.name;
  }
  return "unknown";
}

}  // namespace suspsim
