#pragma once
/// @file scenario_io.h
/// Scenario files in TOML: strict loading, fully resolved saving (`suspsim dump`) and the
/// resolution of a built-in name or a file. The format is docs/scenario_format.md; the keys
/// come from the field lists of field_list.h. toml++ is used only in src/io/scenario_io.cc.

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/scenario/scenario.h"

namespace suspsim {

/// A bad scenario file or string. what() is "FILE:LINE: key: what is wrong, what is allowed"
/// (for a file that cannot be read, with no line and no key: "FILE: cannot open ...").
class ScenarioError : public std::runtime_error {
 public:
  /// `problem` is "what is wrong, what is allowed"; line 0 and an empty key are left out.
  ScenarioError(std::string file, long line, std::string key, std::string_view problem);
  const std::string& file() const noexcept { return file_; }
  long line() const noexcept { return line_; }              ///< 1-based; 0 when there is none
  const std::string& key() const noexcept { return key_; }  ///< dotted, e.g. road.type
  const std::string& problem() const noexcept { return problem_; }  ///< what() after the key

 private:
  std::string file_;
  long line_;
  std::string key_;
  std::string problem_;
};

/// Loads and validates a scenario file. Relative paths inside it (road.csv_path) are taken
/// from the file's folder and stored absolute. Throws ScenarioError.
Scenario LoadScenarioFile(const std::filesystem::path& path);

/// The same for TOML text; `source_name` names it in messages, and its folder (if any, else
/// the working directory) anchors relative paths.
Scenario LoadScenarioString(std::string_view toml, std::string_view source_name);

/// The fully resolved scenario as TOML: every key, in field-list order, numbers in their
/// shortest form that reads back exactly, values with a provenance entry as
/// `{ value = ..., source = "..." }`. Deterministic: LoadScenarioString of it gives a scenario
/// equal to `scenario` (for a valid scenario whose provenance keys all exist).
/// Throws std::invalid_argument for an enum value that has no name.
std::string SaveScenarioToString(const Scenario& scenario);

/// A built-in scenario name (see BuiltinScenarioNames) or the path of a .toml file.
/// Throws ScenarioError (bad file) or std::invalid_argument (neither a name nor a file).
Scenario ResolveScenario(std::string_view name_or_file);

/// Dotted keys of every numeric value of `scenario`, in field-list order
/// (e.g. "faults.heave[0].bias", "initial_state.z_s_m").
std::vector<std::string> ScenarioNumericKeys(const Scenario& scenario);
/// The same keys with their values (integers converted to double).
std::vector<std::pair<std::string, double>> ScenarioNumericValues(const Scenario& scenario);

/// The provenance entries of `scenario` whose key names one of its values (for the run
/// summary: which numbers the paper gave, which were assumed or measured).
std::map<std::string, std::string> ScenarioProvenance(const Scenario& scenario);

}  // namespace suspsim
