#pragma once
/// @file builtin_scenarios.h
/// The scenarios built into suspsim, by name: `paper`, the seed paper's case value by value
/// (docs/paper_scenario.md; `suspsim dump paper` writes it as a file, scenarios/paper.toml).
/// In the scenario layer because each value's provenance tag comes from the field lists' key
/// walk (scenario_edit.h), as a file's does.

#include <string_view>
#include <vector>

#include "suspsim/simulation/scenario.h"

namespace suspsim {

/// Names of the built-in scenarios.
std::vector<std::string_view> BuiltinScenarioNames();
/// Throws std::invalid_argument listing the allowed names.
Scenario BuiltinScenario(std::string_view name);

}  // namespace suspsim
