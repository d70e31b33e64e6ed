#pragma once
/// @file controller_config.h
/// The closed set of controllers, their configuration and the factory.

#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "suspsim/control/controllers/adaptive_fuzzy_ppf.h"
#include "suspsim/control/controllers/afppf_ftc.h"
#include "suspsim/control/controllers/backstepping.h"
#include "suspsim/control/controllers/backstepping_ppf.h"
#include "suspsim/control/controllers/external_controller.h"
#include "suspsim/control/controllers/hook_damping.h"
#include "suspsim/control/controllers/lqr.h"
#include "suspsim/control/controllers/passive.h"
#include "suspsim/control/controllers/plugin_law.h"

namespace suspsim {

enum class ControllerKind {
  kPassive,
  kBackstepping,
  kBacksteppingPpf,
  kAfppfPrinted,
  kAfppf,
  kAfppfFtc,
  kSkyhook,
  kGroundhook,
  kHybrid,
  kLqr,
  kPlugin,
};

/// Every controller's gains; only those of `kind` are used.
struct ControllerConfig {
  ControllerKind kind{ControllerKind::kPassive};
  BacksteppingGains backstepping;
  BacksteppingPpfGains backstepping_ppf;
  AdaptiveFuzzyPpfGains afppf;
  AfppfFtcGains afppf_ftc;
  SkyhookGains skyhook;
  GroundhookGains groundhook;
  HybridHookGains hybrid;
  LqrWeights lqr;
  PluginConfig plugin;  ///< validated only with kind = kPlugin
  bool operator==(const ControllerConfig&) const = default;
};

using AnyController = std::variant<Passive, Backstepping, BacksteppingPpf, AdaptiveFuzzyPpf,
                                   AfppfFtc, HookDamping, Lqr, ExternalController>;

/// Whether a built-in controller drives the actuators. The passive suspension has none: the
/// simulation composes it with no actuation, so no fault acts on it.
template <class C>
inline constexpr bool kDrivesActuators = true;
template <>
inline constexpr bool kDrivesActuators<Passive> = false;

/// Validates the gains of every controller, whichever is chosen (a scenario file holds them
/// all): throws ValidationError (validation_error.h) with the key under the controller's table
/// ("afppf_ftc.k1_per_s", "back_ppf.heave.beta_lower").
void Validate(const ControllerConfig& config);

/// Builds the controller from NOMINAL parameters; throws std::invalid_argument on bad gains (and
/// for a plugin, on a library that cannot be loaded or refuses its parameters).
AnyController MakeController(const ControllerConfig& config, const HalfCarParams& nominal);

struct ControllerInfo {
  ControllerKind kind;
  std::string_view name;         ///< CLI name, e.g. "back-ppf"
  std::string_view description;  ///< one line
  bool drives_actuators{true};   ///< false for the passive suspension: no fault acts on it
  std::string_view gains_table;  ///< its gains' table under [controller] ("" for passive)
  /// One of the paper's six, which `suspsim paper` compares (the baselines and a plugin are not,
  /// unless the scenario's controller is a plugin: then it joins as a seventh).
  bool in_paper{true};
  /// Whether the law reads the road input of its measurement (lqr: the tire deflection; a
  /// plugin may), not only the state.
  bool reads_road{false};
};
/// The controllers in CLI order: the paper's six (passive, backstepping, back-ppf,
/// afppf-printed, afppf, afppf-ftc), then the baselines skyhook, groundhook, hybrid, lqr, and
/// plugin.
std::span<const ControllerInfo> ControllerCatalogue() noexcept;
/// Throws std::invalid_argument listing the allowed names.
ControllerKind ParseControllerKind(std::string_view name);
/// ControllerInfo::drives_actuators of the kind (false for a value outside the enum).
bool DrivesActuators(ControllerKind kind) noexcept;
/// ControllerInfo::reads_road of the kind (false for a value outside the enum).
bool ReadsRoadInput(ControllerKind kind) noexcept;
/// The CLI name; "unknown" for a value outside the enum.
std::string_view ControllerName(ControllerKind kind) noexcept;

}  // namespace suspsim
