#pragma once
/// @file scenario_edit.h
/// Reading and changing one value of a scenario by its dotted file key, the way studies
/// (`suspsim sweep`) and the Python module vary a scenario: "plant.truth.sprung_mass_kg",
/// "faults.heave[0].effectiveness", "road.class", "controller.kind", "initial_state.z_s_m".
/// The keys are those of the scenario file (docs/scenario_format.md), from the same field
/// lists (field_list.h), so a key that works in a file works here and vice versa.

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "suspsim/scenario/scenario.h"

namespace suspsim {

/// A value for a key: a number for number and integer keys; text for text, path and choice
/// keys (a choice by its name: "D" for road.class, "back-ppf" for controller.kind, "rk4" for
/// simulation.integrator; "road.type" by the road type's name).
using ScenarioValue = std::variant<double, std::string>;

/// Every key of `scenario` that SetScenarioValue accepts, in field-list order. Keys of table
/// arrays carry the index ("faults.heave[0].start_s"); only the alternative of the current
/// road type has keys (besides "road.type" itself).
std::vector<std::string> ScenarioKeys(const Scenario& scenario);

/// What a key holds, as the field list declares it (field_list.h): a number, an integer, text,
/// a path, or a choice by name (an enum, or "road.type").
enum class ScenarioKeyKind { kNumber, kInteger, kText, kPath, kChoice };

/// One key of a scenario with its kind and its value (as GetScenarioValue gives it).
struct ScenarioEntry {
  std::string key;
  ScenarioKeyKind kind{ScenarioKeyKind::kNumber};
  ScenarioValue value;
};

/// The keys of ScenarioKeys, in the same order, with their kinds and values (one walk).
std::vector<ScenarioEntry> ScenarioEntries(const Scenario& scenario);

/// The value of one key. Throws ScenarioError (file `source`, no line) for an unknown key.
ScenarioValue GetScenarioValue(const Scenario& scenario, std::string_view key,
                               std::string_view source = "scenario");

/// Sets one value and drops the key's provenance entry (the value is no longer the one the
/// provenance describes). Setting "road.type" to another type replaces the road by the defaults
/// of that type (and drops the provenance of the old road's keys).
/// Throws ScenarioError (file `source`, no line, the key) for an unknown key, text for a number
/// or a number for text, a non-integer or out-of-range value for an integer key, or an unknown
/// choice name; the message lists what is allowed. It does not validate the scenario as a
/// whole: call Validate(scenario) after the last change.
void SetScenarioValue(Scenario& scenario, std::string_view key, const ScenarioValue& value,
                      std::string_view source = "scenario");

}  // namespace suspsim
