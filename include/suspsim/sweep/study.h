#pragma once
/// @file sweep/study.h
/// A study (`suspsim sweep STUDY.toml`): a base scenario, the controllers and fault cases to
/// compare, fixed changes and the varied values (grids and random draws of any scenario value
/// by its dotted key), the number of draws and the study seed. The file format is
/// docs/sweeps.md; loading is strict like the scenario loader (errors are ScenarioError,
/// "FILE:LINE: key: what is wrong; allowed: ...") and checks every key and range against the
/// base scenario before any run. toml++ is used only in src/sweep/study.cc.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "suspsim/control/controller_config.h"
#include "suspsim/io/scenario_edit.h"
#include "suspsim/scenario/scenario.h"

namespace suspsim {
class ExternalLaw;  // control/controllers/external_controller.h
}  // namespace suspsim

namespace suspsim::sweep {

/// How a variable's values are produced. Grids multiply the number of runs; random
/// distributions are drawn once per draw.
enum class Distribution {
  kGrid,             ///< `values = [...]` or `range = { start, stop, step }`: every value
  kUniform,          ///< `uniform = { min, max }`: continuous, [min, max)
  kNormal,           ///< `normal = { mean, std }`
  kTruncatedNormal,  ///< `truncated_normal = { mean, std, min, max }`: normal restricted to [min,
                     ///< max]
  kUniformInteger,   ///< `uniform_integer = { min, max }`: every integer of [min, max] alike
  kChoice,           ///< `choice = [...]`: one of the values, each alike
};

/// What the produced value does to the base scenario's value of each key.
enum class Apply {
  kSet,    ///< the key takes the value
  kAdd,    ///< base + value (e.g. passengers added to the sprung mass, kg)
  kScale,  ///< base * value (e.g. a tolerance factor 0.8..1.2)
};

/// One `[[vary]]` entry.
struct Variable {
  std::vector<std::string> keys;  ///< dotted scenario keys; all take the same value
  Distribution distribution{Distribution::kGrid};
  Apply apply{Apply::kSet};
  std::vector<ScenarioValue> values;  ///< kGrid, kChoice
  double min{0.0}, max{0.0};          ///< kUniform, kTruncatedNormal, kUniformInteger
  double mean{0.0}, std_dev{0.0};     ///< kNormal, kTruncatedNormal
  long line{0};                       ///< where it is in the study file
  bool random() const noexcept { return distribution != Distribution::kGrid; }
};

/// One simulation of a run: a controller with the scenario's faults kept or removed.
struct StudyCase {
  ControllerKind controller{};
  bool fault{true};
  /// The name of one of Study::external_laws, which then runs instead of `controller`; empty
  /// for a built-in law.
  std::string external;
  bool operator==(const StudyCase&) const = default;
};

/// The controller of a case as runs.csv names it: the outside law's name or the built-in's.
std::string CaseControllerName(const StudyCase& c);

/// "afppf/fault-on".
std::string CaseName(const StudyCase& c);

/// A law from outside the library (a Python controller) that joins a study as one more
/// contender. `make` gives a fresh instance for every case of every run; the sweep's threads
/// call it concurrently, so it must be thread-safe. The engine releases each instance when its
/// case ends, on the thread that made it.
struct ExternalContender {
  std::string name;  ///< in runs.csv and the case names, e.g. "python"
  std::function<std::shared_ptr<ExternalLaw>()> make;
};

struct Study {
  std::string name;
  std::string description;
  std::filesystem::path file;  ///< the study file as given ("" for a string)
  std::string text;            ///< the study file's content (fingerprint of a resumed study)
  std::string scenario_ref;    ///< `scenario` as written
  Scenario base;               ///< resolved base scenario with the `[set]` changes applied
  std::vector<std::pair<std::string, ScenarioValue>> fixed;  ///< `[set]`, in file order
  std::vector<StudyCase> cases;                  ///< controllers x faults, controller-major
  std::vector<ExternalContender> external_laws;  ///< see AddExternalContender
  std::vector<Variable> variables;
  long draws{1};  ///< random draws per grid point (1 when nothing is random)
  std::uint64_t seed{0};

  /// Number of grid points: the product of the grid variables' sizes (1 with no grid).
  long GridSize() const;
  /// Runs of the study: GridSize() * draws. Run i is draw i / GridSize() at grid point
  /// i % GridSize(), so a study with fewer draws is a prefix of one with more.
  long NumRuns() const;
  /// Keys of every variable in order (the drawn-value columns of runs.csv).
  std::vector<std::string> VariedKeys() const;
  bool HasRandomVariables() const;
};

/// Loads and checks a study file; the base scenario is a built-in name or a path relative to
/// the study file's folder. Throws ScenarioError.
Study LoadStudyFile(const std::filesystem::path& path);

/// The same for TOML text; `source_name` names it in messages and its folder (if any, else the
/// working directory) anchors the base scenario's path.
Study LoadStudyString(std::string_view toml, std::string_view source_name);

/// Adds an outside law with one case per fault setting of the study's cases (in their order),
/// after the study's cases. Throws std::invalid_argument for an empty name, one with other
/// characters than letters, digits and _ . + -, a name of a built-in law or of a contender
/// already added, or a contender without `make`.
void AddExternalContender(Study& study, ExternalContender contender);

/// Replaces the number of draws (`--draws N`). Throws std::invalid_argument when n < 1, or
/// when n > 1 and the study has no random variable (the runs would be identical).
void SetDraws(Study& study, long n);

}  // namespace suspsim::sweep
