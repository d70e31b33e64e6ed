/// @file sweep/study.cc
/// Loading a study file (docs/sweeps.md) with toml++, strictly: every key is known, every
/// varied key exists in the base scenario with the right kind of value, and every grid value
/// and distribution bound is one the scenario accepts, all checked before any run.

#include "suspsim/sweep/study.h"
#include "io/toml_type_name.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include "suspsim/base/validation_error.h"
#include "suspsim/io/scenario_edit.h"
#include "suspsim/io/scenario_io.h"

namespace suspsim::sweep {
namespace {

namespace fs = std::filesystem;

std::string Dotted(std::string_view prefix, std::string_view key) {
  if (prefix.empty()) return std::string(key);
  return fmt::format("{}.{}", prefix, key);
}

/// The keys that hold integers (a continuous draw cannot go there).
std::set<std::string> IntegerKeys(const Scenario& scenario) {
  std::set<std::string> keys;
  for (ScenarioEntry& entry : ScenarioEntries(scenario)) {
    if (entry.kind == ScenarioKeyKind::kInteger) keys.insert(std::move(entry.key));
  }
  return keys;
}

/* ---- the loader ---------------------------------------------------------------------------- */

std::string FormatValue(const ScenarioValue& v) {
  if (const double* x = std::get_if<double>(&v)) return fmt::format("{}", *x);
  return fmt::format("\"{}\"", std::get<std::string>(v));
}

using detail::TypeName;

constexpr std::string_view kTopKeys[] = {
    "name", "description", "scenario", "controllers", "faults", "draws", "seed", "set", "vary"};
constexpr std::string_view kVaryKeys[] = {"key",
                                          "keys",
                                          "apply",
                                          "values",
                                          "range",
                                          "uniform",
                                          "normal",
                                          "truncated_normal",
                                          "uniform_integer",
                                          "choice"};
constexpr std::string_view kDistributionKeys[] = {
    "values", "range", "uniform", "normal", "truncated_normal", "uniform_integer", "choice"};
constexpr long kMaxGridSize = 1'000'000;
constexpr long kMaxRuns = 100'000'000;
/// A truncated normal must keep at least this much of the normal's mass (rejection sampling).
constexpr double kMinTruncatedMass = 1e-3;

std::string Allowed(std::span<const std::string_view> names) {
  return fmt::format("{}", fmt::join(names, ", "));
}

class StudyLoader {
 public:
  StudyLoader(std::string file, fs::path base_dir)
      : file_(std::move(file)), base_dir_(std::move(base_dir)) {}

  [[noreturn]] void Fail(long line, std::string_view key, std::string_view problem) const {
    throw ScenarioError(file_, line, std::string(key), problem);
  }

  static long LineOf(const toml::node& n, long fallback = 1) {
    const auto line = n.source().begin.line;
    return line > 0 ? static_cast<long>(line) : fallback;
  }

  void CheckKeys(const toml::table& table, std::span<const std::string_view> allowed,
                 std::string_view path) const {
    for (auto&& [k, node] : table) {
      bool known = false;
      for (std::string_view a : allowed) known = known || a == k.str();
      if (!known) {
        const long line =
            k.source().begin.line > 0 ? static_cast<long>(k.source().begin.line) : LineOf(node);
        Fail(line, Dotted(path, k.str()),
             fmt::format("unknown key; allowed: {}", Allowed(allowed)));
      }
    }
  }

  std::string String(const toml::node& n, std::string_view key, std::string_view allowed) const {
    const auto* s = n.as_string();
    if (s == nullptr) {
      Fail(LineOf(n), key,
           fmt::format("expected a string, found {}; allowed: {}", TypeName(n), allowed));
    }
    return s->get();
  }

  double Number(const toml::node& n, std::string_view key,
                std::string_view allowed = "a number") const {
    if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
    if (const auto* f = n.as_floating_point()) {
      if (!std::isfinite(f->get())) {
        Fail(LineOf(n), key, fmt::format("value {} is not finite; allowed: {}", f->get(), allowed));
      }
      return f->get();
    }
    Fail(LineOf(n), key,
         fmt::format("expected a number, found {}; allowed: {}", TypeName(n), allowed));
  }

  ScenarioValue Value(const toml::node& n, std::string_view key) const {
    if (n.is_string()) return n.as_string()->get();
    if (n.is_integer() || n.is_floating_point()) return Number(n, key, "a number or a string");
    Fail(LineOf(n), key,
         fmt::format("expected a number or a string, found {}; allowed: a number or a string",
                     TypeName(n)));
  }

  Study Load(std::string_view text) {
    toml::table root;
    try {
      root = toml::parse(text, file_);
    } catch (const toml::parse_error& e) {
      const auto line = e.source().begin.line;
      Fail(
          line > 0 ? static_cast<long>(line) : 1, "toml",
          fmt::format("syntax error: {}; allowed: TOML v1.0.0 (https://toml.io)", e.description()));
    }
    CheckKeys(root, kTopKeys, "");

    Study study;
    study.file = file_;
    study.text = std::string(text);

    const toml::node* name = root.get("name");
    if (name == nullptr) Fail(1, "name", "missing; allowed: a non-empty string naming the study");
    study.name = String(*name, "name", "a non-empty string");
    if (study.name.empty()) Fail(LineOf(*name), "name", "empty; allowed: a non-empty string");
    if (const toml::node* d = root.get("description")) {
      study.description = String(*d, "description", "a string");
    }

    LoadBase(root, study);
    LoadSet(root, study);
    LoadCases(root, study);
    LoadVariables(root, study);
    LoadCounts(root, study);
    return study;
  }

 private:
  void LoadBase(const toml::table& root, Study& study) {
    const std::string allowed =
        fmt::format("a built-in scenario ({}) or a .toml file relative to the study file",
                    fmt::join(BuiltinScenarioNames(), ", "));
    const toml::node* node = root.get("scenario");
    if (node == nullptr) Fail(1, "scenario", fmt::format("missing; allowed: {}", allowed));
    study.scenario_ref = String(*node, "scenario", allowed);
    const long line = LineOf(*node);
    for (std::string_view builtin : BuiltinScenarioNames()) {
      if (builtin == study.scenario_ref) {
        study.base = BuiltinScenario(builtin);
        return;
      }
    }
    fs::path path(study.scenario_ref);
    if (path.is_relative()) path = base_dir_ / path;
    std::error_code ec;
    if (study.scenario_ref.empty() || !fs::is_regular_file(path, ec)) {
      Fail(line, "scenario",
           fmt::format("\"{}\" is neither a built-in name nor a file; allowed: {}",
                       study.scenario_ref, allowed));
    }
    try {
      study.base = LoadScenarioFile(path.lexically_normal());
    } catch (const std::exception& e) {
      Fail(line, "scenario", fmt::format("the scenario is bad: {}", e.what()));
    }
  }

  /// Flattens `[set]` (dotted keys quoted or as nested tables) in file order.
  void Flatten(const toml::table& table, const std::string& prefix,
               std::vector<std::tuple<std::string, const toml::node*, long>>& out) const {
    for (auto&& [k, node] : table) {
      const std::string key = Dotted(prefix, k.str());
      if (const toml::table* sub = node.as_table()) {
        Flatten(*sub, key, out);
      } else {
        out.emplace_back(key, &node, LineOf(node));
      }
    }
  }

  void LoadSet(const toml::table& root, Study& study) {
    const toml::node* node = root.get("set");
    if (node == nullptr) return;
    const toml::table* table = node->as_table();
    if (table == nullptr) {
      Fail(LineOf(*node), "set",
           fmt::format("expected a table, found {}; allowed: [set] with \"dotted.key\" = value",
                       TypeName(*node)));
    }
    std::vector<std::tuple<std::string, const toml::node*, long>> entries;
    Flatten(*table, "", entries);
    // Sort by line so that the order of changes is the file's (toml++ tables are ordered by key).
    std::stable_sort(entries.begin(), entries.end(),
                     [](const auto& a, const auto& b) { return std::get<2>(a) < std::get<2>(b); });
    for (const auto& [key, value_node, line] : entries) {
      const std::string where = fmt::format("set.{}", key);
      const ScenarioValue value = Value(*value_node, where);
      Set(study.base, key, value, line);
      study.fixed.emplace_back(key, value);
      used_keys_.insert(key);
    }
    try {
      Validate(study.base);
    } catch (const ValidationError& e) {
      // A value of [set] itself is named at its own line, like a scenario file's.
      for (const auto& [key, value_node, line] : entries) {
        if (key == e.key()) Fail(line, key, e.Detail());
      }
      Fail(LineOf(*node), "set", fmt::format("the scenario rejects these values: {}", e.what()));
    } catch (const std::exception& e) {
      Fail(LineOf(*node), "set", fmt::format("the scenario rejects these values: {}", e.what()));
    }
  }

  void Set(Scenario& s, const std::string& key, const ScenarioValue& value, long line) const {
    try {
      SetScenarioValue(s, key, value, file_);
    } catch (const ScenarioError& e) {
      Fail(line, key, e.problem());
    }
  }

  void LoadCases(const toml::table& root, Study& study) const {
    std::vector<std::string_view> names;
    for (const ControllerInfo& info : ControllerCatalogue()) names.push_back(info.name);
    const std::string allowed = fmt::format("\"all\" or a list of {}", fmt::join(names, ", "));
    std::vector<ControllerKind> controllers;
    const toml::node* node = root.get("controllers");
    if (node == nullptr || (node->is_string() && node->as_string()->get() == "all")) {
      // every built-in law; a plugin only when named (it needs the scenario's [controller.plugin])
      // (of those the base scenario's vehicle model has: lqr is the half car's)
      for (const ControllerInfo& info : ControllerCatalogue()) {
        if (info.kind != ControllerKind::kPlugin && IsAvailableFor(study.base.model, info.kind)) {
          controllers.push_back(info.kind);
        }
      }
    } else {
      const toml::array* array = node->as_array();
      if (array == nullptr || array->empty()) {
        Fail(LineOf(*node), "controllers",
             fmt::format("expected \"all\" or a non-empty list, found {}; allowed: {}",
                         node->is_string() ? fmt::format("\"{}\"", node->as_string()->get())
                                           : std::string(TypeName(*node)),
                         allowed));
      }
      for (const toml::node& element : *array) {
        const std::string text = String(element, "controllers", allowed);
        ControllerKind kind{};
        try {
          kind = ParseControllerKind(text);
        } catch (const std::exception&) {
          Fail(LineOf(element), "controllers",
               fmt::format("unknown controller \"{}\"; allowed: {}", text, allowed));
        }
        if (std::find(controllers.begin(), controllers.end(), kind) != controllers.end()) {
          Fail(LineOf(element), "controllers",
               fmt::format("\"{}\" is listed twice; allowed: each controller once", text));
        }
        if (!IsAvailableFor(study.base.model, kind)) {
          std::vector<std::string_view> available;
          for (const ControllerInfo& info : ControllerCatalogue()) {
            if (IsAvailableFor(study.base.model, info.kind)) available.push_back(info.name);
          }
          Fail(LineOf(element), "controllers",
               fmt::format("\"{}\" is not available for plant.model = \"{}\" of scenario "
                           "\"{}\"; allowed: {}",
                           text, ModelName(study.base.model), study.base.name,
                           fmt::join(available, ", ")));
        }
        controllers.push_back(kind);
      }
    }

    std::vector<bool> faults;
    const toml::node* fnode = root.get("faults");
    constexpr std::string_view kFaultAllowed =
        "a list of \"on\" (the scenario's fault schedule) and \"off\" (no fault)";
    if (fnode == nullptr) {
      faults.push_back(HasFaults(study.base));  // a window of the schedule or of a corner
    } else {
      const toml::array* array = fnode->as_array();
      if (array == nullptr || array->empty()) {
        Fail(LineOf(*fnode), "faults",
             fmt::format("expected a non-empty list, found {}; allowed: {}", TypeName(*fnode),
                         kFaultAllowed));
      }
      for (const toml::node& element : *array) {
        const std::string text = String(element, "faults", kFaultAllowed);
        if (text != "on" && text != "off") {
          Fail(LineOf(element), "faults",
               fmt::format("\"{}\" is not allowed; allowed: {}", text, kFaultAllowed));
        }
        const bool on = text == "on";
        if (std::find(faults.begin(), faults.end(), on) != faults.end()) {
          Fail(LineOf(element), "faults",
               fmt::format("\"{}\" is listed twice; allowed: each once", text));
        }
        if (on && !HasFaults(study.base)) {
          Fail(LineOf(element), "faults",
               fmt::format("\"on\" but scenario \"{}\" has no fault schedule; allowed: \"off\", "
                           "or a scenario with [[faults.*]] windows",
                           study.base.name));
        }
        faults.push_back(on);
      }
    }
    for (ControllerKind kind : controllers) {
      for (bool fault : faults) study.cases.push_back({kind, fault, {}});
    }
  }

  void LoadVariables(const toml::table& root, Study& study) {
    const toml::node* node = root.get("vary");
    if (node == nullptr) return;
    const toml::array* array = node->as_array();
    if (array == nullptr) {
      Fail(LineOf(*node), "vary",
           fmt::format("expected an array of tables, found {}; allowed: [[vary]] tables",
                       TypeName(*node)));
    }
    const std::set<std::string> integer_keys = IntegerKeys(study.base);
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node& element = *array->get(i);
      const std::string path = fmt::format("vary[{}]", i);
      const toml::table* table = element.as_table();
      if (table == nullptr) {
        Fail(LineOf(element), path,
             fmt::format("expected a table, found {}; allowed: a [[vary]] table",
                         TypeName(element)));
      }
      CheckKeys(*table, kVaryKeys, path);
      study.variables.push_back(
          LoadVariable(*table, path, LineOf(element), study.base, integer_keys));
    }
  }

  /// What the steps of LoadVariable share about one [[vary]] table.
  struct VaryEntry {
    const toml::table& table;
    std::string path;  ///< "vary[i]"
    long line;
    bool numeric{true};               ///< its keys hold numbers (else text)
    bool integer{false};              ///< one of its keys holds an integer
    const toml::node* dist{nullptr};  ///< the distribution's node
    std::string_view dist_name{};     ///< and its key
    std::string dkey{};               ///< "vary[i].<distribution>"
    long dline{0};
  };

  Variable LoadVariable(const toml::table& table, const std::string& path, long line,
                        const Scenario& base, const std::set<std::string>& integer_keys) {
    Variable v;
    v.line = line;
    VaryEntry entry{.table = table, .path = path, .line = line};
    LoadVariableKeys(entry, v, base, integer_keys);
    LoadApply(entry, v);
    FindDistribution(entry);
    LoadDistribution(entry, v);
    // Text values only for text keys, numbers only for number keys.
    for (const ScenarioValue& x : v.values) {
      if (std::holds_alternative<double>(x) != entry.numeric) {
        Fail(entry.dline, entry.dkey,
             fmt::format("value {} for {} key {}; allowed: {}", FormatValue(x),
                         entry.numeric ? "number" : "text", v.keys.front(),
                         entry.numeric ? "numbers" : "strings"));
      }
    }
    ProbeValues(entry, v, base);
    return v;
  }

  /// The keys as written (`key` or `keys`), with their lines.
  std::vector<std::pair<std::string, long>> NamedKeys(const VaryEntry& entry) const {
    const toml::node* key = entry.table.get("key");
    const toml::node* keys = entry.table.get("keys");
    constexpr std::string_view kKeyAllowed =
        "key = \"dotted.scenario.key\" or keys = [\"...\", ...] (docs/scenario_format.md)";
    if ((key == nullptr) == (keys == nullptr)) {
      Fail(entry.line, entry.path,
           fmt::format("{}; allowed: {}", key == nullptr ? "no key" : "both key and keys",
                       kKeyAllowed));
    }
    std::vector<std::pair<std::string, long>> named;
    if (key != nullptr) {
      named.emplace_back(String(*key, Dotted(entry.path, "key"), kKeyAllowed), LineOf(*key));
      return named;
    }
    const toml::array* list = keys->as_array();
    if (list == nullptr || list->empty()) {
      Fail(LineOf(*keys), Dotted(entry.path, "keys"),
           fmt::format("expected a non-empty list of strings; allowed: {}", kKeyAllowed));
    }
    for (const toml::node& k : *list) {
      named.emplace_back(String(k, Dotted(entry.path, "keys"), kKeyAllowed), LineOf(k));
    }
    return named;
  }

  /// Every key exists, once in the study; all of one variable hold the same kind of value.
  void LoadVariableKeys(VaryEntry& entry, Variable& v, const Scenario& base,
                        const std::set<std::string>& integer_keys) {
    std::optional<bool> numeric;
    for (const auto& [k, kline] : NamedKeys(entry)) {
      try {
        (void)GetScenarioValue(base, k, file_);
      } catch (const ScenarioError& e) {
        Fail(kline, k, e.problem());
      }
      if (k == "controller.kind") {
        Fail(kline, k, "the controller is chosen by the study; allowed: controllers = [...]");
      }
      if (k == "plant.model") {
        // runs.csv's columns are the base model's metrics
        Fail(kline, k,
             "the vehicle model is not varied; allowed: one study per model (plant.model in the "
             "scenario or in [set])");
      }
      if (!used_keys_.insert(k).second) {
        Fail(kline, k, "varied or set twice; allowed: each key in one [[vary]] or [set] only");
      }
      const bool is_number = std::holds_alternative<double>(GetScenarioValue(base, k, file_));
      if (numeric && *numeric != is_number) {
        Fail(kline, k,
             "a number and a text key in one [[vary]]; allowed: keys that all hold numbers or "
             "all hold text");
      }
      numeric = is_number;
      entry.integer = entry.integer || integer_keys.contains(k);
      v.keys.push_back(k);
    }
    entry.numeric = *numeric;
  }

  void LoadApply(const VaryEntry& entry, Variable& v) const {
    const toml::node* a = entry.table.get("apply");
    if (a == nullptr) return;
    constexpr std::string_view kApplyAllowed =
        "\"set\" (the value), \"add\" (base + value) or \"scale\" (base * value)";
    const std::string key = Dotted(entry.path, "apply");
    const std::string text = String(*a, key, kApplyAllowed);
    if (text == "set") {
      v.apply = Apply::kSet;
    } else if (text == "add") {
      v.apply = Apply::kAdd;
    } else if (text == "scale") {
      v.apply = Apply::kScale;
    } else {
      Fail(LineOf(*a), key, fmt::format("\"{}\" is not allowed; allowed: {}", text, kApplyAllowed));
    }
    if (v.apply != Apply::kSet && !entry.numeric) {
      Fail(LineOf(*a), key,
           fmt::format("\"{}\" on text key {}; allowed: \"set\" for text keys", text,
                       v.keys.front()));
    }
  }

  /// Exactly one distribution.
  void FindDistribution(VaryEntry& entry) const {
    for (std::string_view d : kDistributionKeys) {
      if (const toml::node* n = entry.table.get(d)) {
        if (entry.dist != nullptr) {
          Fail(LineOf(*n), Dotted(entry.path, d),
               fmt::format("a second distribution beside {}; allowed: one of {}", entry.dist_name,
                           Allowed(kDistributionKeys)));
        }
        entry.dist = n;
        entry.dist_name = d;
      }
    }
    if (entry.dist == nullptr) {
      Fail(
          entry.line, entry.path,
          fmt::format("no values or distribution; allowed: one of {}", Allowed(kDistributionKeys)));
    }
    entry.dkey = Dotted(entry.path, entry.dist_name);
    entry.dline = LineOf(*entry.dist);
  }

  void LoadDistribution(const VaryEntry& entry, Variable& v) const {
    const std::string_view name = entry.dist_name;
    if (name == "values" || name == "choice") {
      v.distribution = name == "values" ? Distribution::kGrid : Distribution::kChoice;
      const toml::array* list = entry.dist->as_array();
      if (list == nullptr || list->empty()) {
        Fail(entry.dline, entry.dkey,
             "expected a non-empty list; allowed: [value, ...] of numbers or strings");
      }
      for (const toml::node& x : *list) v.values.push_back(Value(x, entry.dkey));
    } else if (name == "range") {
      LoadRange(entry, v);
    } else if (name == "uniform") {
      RequireContinuousKey(entry, v);
      constexpr std::string_view kFields[] = {"min", "max"};
      const toml::table& t = DistributionTable(entry, kFields);
      v.distribution = Distribution::kUniform;
      v.min = DistributionField(entry, t, "min");
      v.max = DistributionField(entry, t, "max");
      RequireMaxAboveMin(entry, t, v);
    } else if (name == "uniform_integer") {
      LoadUniformInteger(entry, v);
    } else {  // normal, truncated_normal
      LoadNormal(entry, v);
    }
  }

  /// The distribution's table, with exactly `fields`.
  const toml::table& DistributionTable(const VaryEntry& entry,
                                       std::span<const std::string_view> fields) const {
    const toml::table* t = entry.dist->as_table();
    if (t == nullptr) {
      Fail(entry.dline, entry.dkey,
           fmt::format("expected a table, found {}; allowed: {{ {} }}", TypeName(*entry.dist),
                       Allowed(fields)));
    }
    CheckKeys(*t, fields, entry.dkey);
    for (std::string_view f : fields) {
      if (t->get(f) == nullptr) {
        Fail(entry.dline, Dotted(entry.dkey, f),
             fmt::format("missing; allowed: {{ {} }}", Allowed(fields)));
      }
    }
    return *t;
  }

  double DistributionField(const VaryEntry& entry, const toml::table& t, std::string_view f) const {
    return Number(*t.get(f), Dotted(entry.dkey, f));
  }

  void RequireNumberKey(const VaryEntry& entry, const Variable& v) const {
    if (!entry.numeric) {
      Fail(entry.dline, entry.dkey,
           fmt::format("a numeric distribution for text key {}; allowed: values or choice",
                       v.keys.front()));
    }
  }

  void RequireContinuousKey(const VaryEntry& entry, const Variable& v) const {
    RequireNumberKey(entry, v);
    if (entry.integer) {
      Fail(entry.dline, entry.dkey,
           fmt::format("a continuous distribution for integer key {}; allowed: values, range, "
                       "uniform_integer or choice",
                       v.keys.front()));
    }
  }

  void RequireMaxAboveMin(const VaryEntry& entry, const toml::table& t, const Variable& v) const {
    if (!(v.max > v.min)) {
      Fail(LineOf(*t.get("max")), Dotted(entry.dkey, "max"),
           fmt::format("value {} is not above min {}; allowed: max > min", v.max, v.min));
    }
  }

  void LoadRange(const VaryEntry& entry, Variable& v) const {
    RequireNumberKey(entry, v);
    constexpr std::string_view kFields[] = {"start", "stop", "step"};
    const toml::table& t = DistributionTable(entry, kFields);
    const double start = DistributionField(entry, t, "start");
    const double stop = DistributionField(entry, t, "stop");
    const double step = DistributionField(entry, t, "step");
    if (!(step > 0.0)) {
      Fail(LineOf(*t.get("step")), Dotted(entry.dkey, "step"),
           fmt::format("value {} must be > 0; allowed: a positive step", step));
    }
    if (stop < start) {
      Fail(LineOf(*t.get("stop")), Dotted(entry.dkey, "stop"),
           fmt::format("value {} is below start {}; allowed: stop >= start", stop, start));
    }
    const double count = std::floor((stop - start) / step * (1.0 + 1e-12) + 1e-9) + 1.0;
    if (count > static_cast<double>(kMaxGridSize)) {
      Fail(entry.dline, entry.dkey,
           fmt::format("{} values; allowed: at most {}", count, kMaxGridSize));
    }
    v.distribution = Distribution::kGrid;
    for (long k = 0; k < static_cast<long>(count); ++k) {
      v.values.emplace_back(start + static_cast<double>(k) * step);
    }
  }

  void LoadUniformInteger(const VaryEntry& entry, Variable& v) const {
    RequireNumberKey(entry, v);
    constexpr std::string_view kFields[] = {"min", "max"};
    const toml::table& t = DistributionTable(entry, kFields);
    v.distribution = Distribution::kUniformInteger;
    for (std::string_view f : kFields) {
      if (!t.get(f)->is_integer()) {
        Fail(
            LineOf(*t.get(f)), Dotted(entry.dkey, f),
            fmt::format("expected an integer, found {}; allowed: an integer", TypeName(*t.get(f))));
      }
    }
    v.min = DistributionField(entry, t, "min");
    v.max = DistributionField(entry, t, "max");
    if (v.max < v.min) {
      Fail(LineOf(*t.get("max")), Dotted(entry.dkey, "max"),
           fmt::format("value {} is below min {}; allowed: max >= min", v.max, v.min));
    }
  }

  void LoadNormal(const VaryEntry& entry, Variable& v) const {
    RequireContinuousKey(entry, v);
    const bool truncated = entry.dist_name == "truncated_normal";
    constexpr std::string_view kNormal[] = {"mean", "std"};
    constexpr std::string_view kTruncated[] = {"mean", "std", "min", "max"};
    const toml::table& t =
        truncated ? DistributionTable(entry, kTruncated) : DistributionTable(entry, kNormal);
    v.distribution = truncated ? Distribution::kTruncatedNormal : Distribution::kNormal;
    v.mean = DistributionField(entry, t, "mean");
    v.std_dev = DistributionField(entry, t, "std");
    if (!(v.std_dev > 0.0)) {
      Fail(LineOf(*t.get("std")), Dotted(entry.dkey, "std"),
           fmt::format("value {} must be > 0; allowed: a positive standard deviation", v.std_dev));
    }
    if (!truncated) return;
    v.min = DistributionField(entry, t, "min");
    v.max = DistributionField(entry, t, "max");
    RequireMaxAboveMin(entry, t, v);
    const auto phi = [&](double x) {
      return 0.5 * std::erfc(-(x - v.mean) / (v.std_dev * std::sqrt(2.0)));
    };
    const double mass = phi(v.max) - phi(v.min);
    if (!(mass >= kMinTruncatedMass)) {
      Fail(entry.dline, entry.dkey,
           fmt::format("[min, max] holds {:.3g} of the normal's probability; allowed: an "
                       "interval holding at least {}",
                       mass, kMinTruncatedMass));
    }
  }

  /// Every grid or choice value and every bound, set alone on the base scenario, must be
  /// accepted: a bad range is rejected here, not in the middle of the study.
  void ProbeValues(const VaryEntry& entry, const Variable& v, const Scenario& base) const {
    std::vector<ScenarioValue> probes = v.values;
    switch (v.distribution) {
      case Distribution::kUniform:
      case Distribution::kUniformInteger:
      case Distribution::kTruncatedNormal:
        probes.emplace_back(v.min);
        probes.emplace_back(v.max);
        break;
      case Distribution::kNormal: probes.emplace_back(v.mean); break;
      default: break;
    }
    for (const ScenarioValue& probe : probes) {
      Scenario s = base;
      for (const std::string& k : v.keys) {
        ScenarioValue value = probe;
        if (v.apply != Apply::kSet) {
          const double b = std::get<double>(GetScenarioValue(base, k, file_));
          const double x = std::get<double>(probe);
          value = v.apply == Apply::kAdd ? b + x : b * x;
        }
        Set(s, k, value, entry.dline);
      }
      try {
        Validate(s);
      } catch (const std::exception& e) {
        Fail(entry.dline, v.keys.front(),
             fmt::format("value {} ({} {}) is rejected by the scenario: {}; allowed: values the "
                         "scenario accepts",
                         FormatValue(probe), entry.dist_name,
                         v.apply == Apply::kSet   ? "set"
                         : v.apply == Apply::kAdd ? "added"
                                                  : "scaling",
                         e.what()));
      }
    }
  }

  void LoadCounts(const toml::table& root, Study& study) const {
    const bool random = study.HasRandomVariables();
    if (const toml::node* d = root.get("draws")) {
      const auto* i = d->as_integer();
      if (i == nullptr || i->get() < 1 || i->get() > kMaxRuns) {
        Fail(LineOf(*d), "draws",
             fmt::format("{} is not allowed; allowed: an integer from 1 to {}",
                         i == nullptr ? std::string(TypeName(*d)) : fmt::format("{}", i->get()),
                         kMaxRuns));
      }
      if (i->get() > 1 && !random) {
        Fail(LineOf(*d), "draws",
             fmt::format("{} draws but no random variable (the runs would be identical); "
                         "allowed: 1, or a [[vary]] with a random distribution",
                         i->get()));
      }
      study.draws = static_cast<long>(i->get());
    }
    if (const toml::node* s = root.get("seed")) {
      const auto* i = s->as_integer();
      if (i == nullptr || i->get() < 0) {
        Fail(LineOf(*s), "seed",
             fmt::format("{} is not allowed; allowed: an integer from 0 to {}",
                         i == nullptr ? std::string(TypeName(*s)) : fmt::format("{}", i->get()),
                         std::numeric_limits<std::int64_t>::max()));
      }
      study.seed = static_cast<std::uint64_t>(i->get());
    }
    if (static_cast<double>(study.GridSize()) * static_cast<double>(study.draws) >
        static_cast<double>(kMaxRuns)) {
      Fail(1, "draws",
           fmt::format("{} grid points x {} draws; allowed: at most {} runs", study.GridSize(),
                       study.draws, kMaxRuns));
    }
  }

  std::string file_;
  fs::path base_dir_;
  std::set<std::string> used_keys_;
};

}  // namespace

std::string CaseControllerName(const StudyCase& c) {
  return c.external.empty() ? std::string(ControllerName(c.controller)) : c.external;
}

std::string CaseName(const StudyCase& c) {
  return fmt::format("{}/fault-{}", CaseControllerName(c), c.fault ? "on" : "off");
}

long Study::GridSize() const {
  long n = 1;
  for (const Variable& v : variables) {
    if (!v.random()) n *= static_cast<long>(v.values.size());
  }
  return n;
}

long Study::NumRuns() const { return GridSize() * draws; }

std::vector<std::string> Study::VariedKeys() const {
  std::vector<std::string> keys;
  for (const Variable& v : variables) keys.insert(keys.end(), v.keys.begin(), v.keys.end());
  return keys;
}

bool Study::HasRandomVariables() const {
  return std::any_of(variables.begin(), variables.end(),
                     [](const Variable& v) { return v.random(); });
}

Study LoadStudyString(std::string_view toml, std::string_view source_name) {
  const fs::path folder = fs::path(source_name).parent_path();
  StudyLoader loader(std::string(source_name),
                     folder.empty() ? fs::current_path() : fs::absolute(folder));
  return loader.Load(toml);
}

Study LoadStudyFile(const fs::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw ScenarioError(file, 0, "", "is a folder; allowed: a readable study TOML file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(file, 0, "", "cannot open; allowed: a readable study TOML file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(file, 0, "", "read error; allowed: a readable study TOML file");
  return LoadStudyString(text.str(), file);
}

void AddExternalContender(Study& study, ExternalContender contender) {
  if (contender.name.empty()) throw std::invalid_argument("an outside law needs a name");
  // it becomes a CSV field, a case name "NAME/fault-on" and an HDF5 group name
  const auto allowed = [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) != 0 || ch == '_' || ch == '.' ||
           ch == '+' || ch == '-';
  };
  if (!std::all_of(contender.name.begin(), contender.name.end(), allowed)) {
    throw std::invalid_argument(fmt::format(
        "outside law '{}': allowed: letters, digits and _ . + - in its name", contender.name));
  }
  if (!contender.make) {
    throw std::invalid_argument(fmt::format("outside law '{}': no factory", contender.name));
  }
  if (study.base.model != VehicleModelKind::kHalf) {
    // refused here, once, rather than as an invalid case in every run
    throw std::invalid_argument(fmt::format(
        "outside law '{}': outside laws run on the half car only; study '{}' runs plant.model = "
        "\"{}\"",
        contender.name, study.name, ModelName(study.base.model)));
  }
  for (const ControllerInfo& info : ControllerCatalogue()) {
    if (contender.name == info.name) {
      throw std::invalid_argument(fmt::format(
          "outside law '{}': the name of a built-in controller; choose another", contender.name));
    }
  }
  for (const ExternalContender& other : study.external_laws) {
    if (contender.name == other.name) {
      throw std::invalid_argument(
          fmt::format("outside law '{}': added twice; give each its own name", contender.name));
    }
  }
  std::vector<bool> faults;  // the study's fault settings in the order of its cases
  for (const StudyCase& c : study.cases) {
    if (std::find(faults.begin(), faults.end(), c.fault) == faults.end()) faults.push_back(c.fault);
  }
  for (const bool fault : faults) {
    study.cases.push_back(StudyCase{ControllerKind{}, fault, contender.name});
  }
  study.external_laws.push_back(std::move(contender));
}

void SetDraws(Study& study, long n) {
  if (n < 1) throw std::invalid_argument(fmt::format("--draws {}: allowed: at least 1", n));
  if (n > 1 && !study.HasRandomVariables()) {
    throw std::invalid_argument(fmt::format(
        "--draws {}: study \"{}\" has no random variable (the runs would be identical); "
        "allowed: 1",
        n, study.name));
  }
  study.draws = n;
}

}  // namespace suspsim::sweep
