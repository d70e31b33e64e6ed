#pragma once
/// @file scenario_overrides.h
/// Changing a scenario from the command line: `--set KEY=VALUE` for any key of the scenario
/// file and `--gain KEY=VALUE` for a key of the selected controller's table, both through the
/// dotted-key editor (scenario_edit.h), so that the keys, kinds and errors are those of a file.

#include <string>
#include <string_view>
#include <vector>

#include "suspsim/scenario/scenario.h"

namespace suspsim {

/// The keys `--gain` accepts for the scenario's controller: the keys of its table
/// (controller.<table>.KEY, e.g. `k1_per_s`, `heave.delta_0`), in file order; none for passive.
std::vector<std::string> GainKeys(const Scenario& scenario);

/// `--gain KEY=VALUE`: sets controller.<table>.KEY of the scenario's controller. KEY is one of
/// GainKeys, or the start of exactly one of them up to an underscore (`k1` for `k1_per_s`).
/// Throws std::invalid_argument listing the allowed keys, or for a malformed pair.
void ApplyGainOverride(Scenario& scenario, std::string_view assignment);

/// `--set KEY=VALUE`: sets any key of the scenario file (ScenarioKeys), the value read as a
/// number for number and integer keys and as text otherwise. Throws ScenarioError (source
/// "--set", the key; the allowed keys or values) like a file with that value would.
void ApplySetOverride(Scenario& scenario, std::string_view assignment);

/// `--plugin-param KEY=NUMBER`: sets the plugin parameter KEY (adds it, or replaces one of that
/// name). Throws std::invalid_argument for a malformed pair or a value that is not a finite
/// number.
void ApplyPluginParam(PluginConfig& plugin, std::string_view assignment);

}  // namespace suspsim
