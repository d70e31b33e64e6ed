#pragma once
/// @file gain_overrides.h
/// Setting a controller gain by name (CLI `--gain NAME=VALUE`).

#include <string>
#include <string_view>
#include <vector>

#include "suspsim/controller_config.h"

namespace suspsim {

/// Gain names accepted for `kind` (empty for passive).
std::vector<std::string_view> GainNames(ControllerKind kind);

/// Sets gain `name` of the controller selected by config.kind. Throws std::invalid_argument
/// listing the allowed names when `name` is unknown for that controller.
void SetGain(ControllerConfig& config, std::string_view name, double value);

/// Parses "NAME=VALUE" and applies it; throws std::invalid_argument on a malformed pair.
void ApplyGainOverride(ControllerConfig& config, std::string_view assignment);

}  // namespace suspsim
