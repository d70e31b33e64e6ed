#include "suspsim/io/scenario_overrides.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "suspsim/io/scenario_edit.h"
#include "suspsim/io/scenario_io.h"

namespace suspsim {
namespace {

struct Assignment {
  std::string key;
  std::string text;
};

Assignment SplitAssignment(std::string_view option, std::string_view assignment,
                           std::string_view example) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw std::invalid_argument(
        fmt::format("{} '{}': expected KEY=VALUE, e.g. {}", option, assignment, example));
  }
  return {std::string(assignment.substr(0, eq)), std::string(assignment.substr(eq + 1))};
}

/// The whole of `text` as a finite number, or nothing.
bool ParseNumber(const std::string& text, double* value) {
  std::size_t used = 0;
  try {
    *value = std::stod(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == text.size() && std::isfinite(*value);
}

/// The value of an assignment as a finite number; throws naming the option otherwise.
double FiniteValue(std::string_view option, std::string_view assignment, const Assignment& a) {
  double value = 0.0;
  if (!ParseNumber(a.text, &value)) {
    throw std::invalid_argument(
        fmt::format("{} '{}': '{}' is not a finite number", option, assignment, a.text));
  }
  return value;
}

std::string TablePrefix(const Scenario& scenario) {
  for (const ControllerInfo& info : ControllerCatalogue()) {
    if (info.kind == scenario.controller.kind && !info.gains_table.empty()) {
      return fmt::format("controller.{}.", info.gains_table);
    }
  }
  return {};
}

}  // namespace

std::vector<std::string> GainKeys(const Scenario& scenario) {
  const std::string prefix = TablePrefix(scenario);
  std::vector<std::string> keys;
  if (prefix.empty()) return keys;
  for (const std::string& key : ScenarioKeys(scenario)) {
    if (key.starts_with(prefix)) keys.push_back(key.substr(prefix.size()));
  }
  return keys;
}

void ApplyGainOverride(Scenario& scenario, std::string_view assignment) {
  const Assignment a = SplitAssignment("--gain", assignment, "k1_per_s=40");
  const double value = FiniteValue("--gain", assignment, a);
  const std::vector<std::string> keys = GainKeys(scenario);
  std::vector<std::string> matches;
  for (const std::string& key : keys) {
    if (key == a.key) {
      matches = {key};
      break;
    }
    if (key.starts_with(a.key + "_")) matches.push_back(key);
  }
  if (matches.size() != 1) {
    throw std::invalid_argument(
        fmt::format("gain '{}' is {} of controller '{}': allowed are {}", a.key,
                    matches.empty() ? "not a gain" : "ambiguous for the gains",
                    ControllerName(scenario.controller.kind),
                    keys.empty() ? std::string("none") : fmt::format("{}", fmt::join(keys, ", "))));
  }
  SetScenarioValue(scenario, TablePrefix(scenario) + matches.front(), value, "--gain");
}

void ApplySetOverride(Scenario& scenario, std::string_view assignment) {
  const Assignment a = SplitAssignment("--set", assignment, "plant.truth.sprung_mass_kg=1400");
  ScenarioKeyKind kind = ScenarioKeyKind::kText;
  for (const ScenarioEntry& entry : ScenarioEntries(scenario)) {
    if (entry.key == a.key) kind = entry.kind;
  }
  const bool numeric = kind == ScenarioKeyKind::kNumber || kind == ScenarioKeyKind::kInteger;
  double value = 0.0;
  if (numeric && !ParseNumber(a.text, &value)) {
    throw ScenarioError(
        "--set", 0, a.key,
        fmt::format("value '{}' is not a number; allowed: a finite number", a.text));
  }
  // an unknown key is refused by SetScenarioValue, with the keys that exist
  if (numeric) {
    SetScenarioValue(scenario, a.key, value, "--set");
  } else {
    SetScenarioValue(scenario, a.key, a.text, "--set");
  }
}

}  // namespace suspsim

namespace suspsim {

void ApplyPluginParam(PluginConfig& plugin, std::string_view assignment) {
  const Assignment a = SplitAssignment("--plugin-param", assignment, "gain_Ns_per_m=4000");
  const double value = FiniteValue("--plugin-param", assignment, a);
  for (PluginParam& p : plugin.params) {
    if (p.key == a.key) {
      p.value = value;
      return;
    }
  }
  plugin.params.push_back({a.key, value});
}

}  // namespace suspsim
