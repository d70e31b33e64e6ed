#include "suspsim/io/scenario_edit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "suspsim/io/scenario_io.h"
#include "suspsim/scenario/field_list.h"

namespace suspsim {
namespace {

/// What one walk over the field lists does: list every key with its kind and value, or read or
/// write the one key.
struct EditJob {
  enum class Mode { kList, kGet, kSet };
  Mode mode{Mode::kList};
  std::string_view target;           ///< kGet, kSet
  const ScenarioValue* in{nullptr};  ///< kSet
  ScenarioValue out;                 ///< kGet
  bool found{false};
  std::vector<ScenarioEntry> entries;  ///< kList
  std::string source;
};

std::string Dotted(std::string_view prefix, std::string_view key) {
  if (prefix.empty()) return std::string(key);
  return fmt::format("{}.{}", prefix, key);
}

[[noreturn]] void Fail(const EditJob& job, std::string_view problem) {
  throw ScenarioError(job.source, 0, std::string(job.target), problem);
}

std::string_view KindOf(const ScenarioValue& v) {
  return std::holds_alternative<double>(v) ? "a number" : "text";
}

/// The field-list visitor of the edit (see field_list.h for the protocol).
class Editor {
 public:
  static constexpr bool kLoading = false;

  Editor(EditJob& job, std::string path) : job_(job), path_(std::move(path)) {}

  void Number(std::string_view key, double& value, FieldNeed = FieldNeed::kOptional) {
    if (!Hit(key, ScenarioKeyKind::kNumber)) return;
    if (Reading()) {
      Out() = value;
    } else {
      value = NumberIn("a number");
    }
  }

  template <class T>
  void Integer(std::string_view key, T& value, FieldNeed = FieldNeed::kOptional) {
    if (!Hit(key, ScenarioKeyKind::kInteger)) return;
    if (Reading()) {
      Out() = static_cast<double>(value);
      return;
    }
    using Limits = std::numeric_limits<T>;
    const std::string allowed = fmt::format("an integer in [{}, {}]", Limits::min(), Limits::max());
    const double x = NumberIn(allowed);
    const double lo = static_cast<double>(Limits::min());
    const double hi = static_cast<double>(Limits::max());
    // For 64-bit types `hi` rounds up to 2^63 or 2^64, which is itself out of range.
    const bool above = Limits::digits > std::numeric_limits<double>::digits ? x >= hi : x > hi;
    if (!std::isfinite(x) || x != std::floor(x) || x < lo || above) {
      Fail(job_, fmt::format("{} is not an integer in range; allowed: {}", x, allowed));
    }
    value = static_cast<T>(x);
  }

  void Text(std::string_view key, std::string& value, FieldNeed = FieldNeed::kOptional) {
    if (!Hit(key, ScenarioKeyKind::kText)) return;
    if (Reading()) {
      Out() = value;
    } else {
      value = TextIn("text");
    }
  }

  void Path(std::string_view key, std::filesystem::path& value, FieldNeed = FieldNeed::kOptional) {
    if (!Hit(key, ScenarioKeyKind::kPath)) return;
    if (Reading()) {
      Out() = value.string();
    } else {
      value = std::filesystem::absolute(TextIn("a path"));
    }
  }

  template <class T>
  void Choice(std::string_view key, T& value, std::span<const NamedValue<T>> names,
              FieldNeed = FieldNeed::kOptional) {
    if (!Hit(key, ScenarioKeyKind::kChoice)) return;
    if (Reading()) {
      for (const auto& n : names) {
        if (n.value == value) Out() = std::string(n.name);
      }
      return;
    }
    std::vector<std::string_view> spelled;
    for (const auto& n : names) spelled.push_back(n.name);
    const std::string allowed = fmt::format("one of {}", fmt::join(spelled, ", "));
    const std::string name = TextIn(allowed);
    for (const auto& n : names) {
      if (n.name == name) {
        value = n.value;
        return;
      }
    }
    Fail(job_, fmt::format("unknown name '{}'; allowed: {}", name, allowed));
  }

  template <class F>
  void Table(std::string_view key, F&& fields) {
    Editor sub(job_, Dotted(path_, key));
    if constexpr (std::is_invocable_v<F&, Editor&>) {
      fields(sub);
    } else {
      VisitFields(fields, sub);
    }
  }

  template <class T>
  void TableArray(std::string_view key, std::vector<T>& values) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      Editor sub(job_, fmt::format("{}[{}]", Dotted(path_, key), i));
      VisitFields(values[i], sub);
    }
  }

  /// The parameters the scenario has (a new name cannot be set: the table's keys are free).
  void NumberMap(std::string_view key, std::vector<PluginParam>& values) {
    Editor sub(job_, Dotted(path_, key));
    for (PluginParam& p : values) sub.Number(p.key, p.value);
  }

  template <std::size_t N>
  void NamedArray(std::string_view key, std::array<double, N>& values,
                  std::span<const std::string_view> names) {
    Editor sub(job_, Dotted(path_, key));
    for (std::size_t i = 0; i < N; ++i) sub.Number(names[i], values[i]);
  }

  template <class... A>
  void Variant(std::string_view key, std::variant<A...>& value,
               std::span<const std::string_view> names, FieldNeed = FieldNeed::kOptional) {
    if (Hit(key, ScenarioKeyKind::kChoice)) {
      if (Reading()) {
        Out() = std::string(names[value.index()]);
      } else {
        const std::string allowed = fmt::format("one of {}", fmt::join(names, ", "));
        const std::string name = TextIn(allowed);
        std::size_t index = names.size();
        for (std::size_t i = 0; i < names.size(); ++i) {
          if (names[i] == name) index = i;
        }
        if (index == names.size()) {
          Fail(job_, fmt::format("unknown name '{}'; allowed: {}", name, allowed));
        }
        // Another type starts from its defaults; the same type keeps its values.
        if (index != value.index()) {
          value = Make<std::variant<A...>>(index, std::index_sequence_for<A...>{});
        }
      }
      if (job_.mode != EditJob::Mode::kList) return;
    }
    // The keys of the current alternative follow the tag in the same table.
    std::visit([this](auto& alternative) { VisitFields(alternative, *this); }, value);
  }

 private:
  /// Whether `key` (under this table) is the job's key; in list mode every key is, and is
  /// listed with its kind.
  bool Hit(std::string_view key, ScenarioKeyKind kind) {
    std::string dotted = Dotted(path_, key);
    if (job_.mode == EditJob::Mode::kList) {
      job_.entries.push_back({std::move(dotted), kind, {}});
      return true;
    }
    if (job_.found || dotted != job_.target) return false;
    job_.found = true;
    return true;
  }

  /// Whether the hit key's value is read (kGet, kList) rather than written (kSet).
  bool Reading() const { return job_.mode != EditJob::Mode::kSet; }

  /// Where a read value goes: the listed entry, or the job's one value.
  ScenarioValue& Out() {
    return job_.mode == EditJob::Mode::kList ? job_.entries.back().value : job_.out;
  }

  double NumberIn(std::string_view allowed) const {
    if (const auto* x = std::get_if<double>(job_.in)) return *x;
    Fail(job_, fmt::format("{} for a number key; allowed: {}", KindOf(*job_.in), allowed));
  }

  std::string TextIn(std::string_view allowed) const {
    if (const auto* s = std::get_if<std::string>(job_.in)) return *s;
    Fail(job_, fmt::format("{} for a text key; allowed: {}", KindOf(*job_.in), allowed));
  }

  template <class Var, std::size_t... I>
  static Var Make(std::size_t index, std::index_sequence<I...>) {
    Var v;
    ((index == I ? static_cast<void>(v.template emplace<I>()) : static_cast<void>(0)), ...);
    return v;
  }

  EditJob& job_;
  std::string path_;
};

void Walk(Scenario& scenario, EditJob& job) {
  Editor editor(job, "");
  VisitFields(scenario, editor);
}

[[noreturn]] void FailUnknown(const Scenario& scenario, const EditJob& job) {
  // Name the keys that share the unknown key's table, so a typo shows its neighbours.
  const std::string_view target = job.target;
  const std::size_t dot = target.rfind('.');
  const std::string_view table = dot == std::string_view::npos ? "" : target.substr(0, dot + 1);
  std::vector<std::string> near;
  for (const std::string& k : ScenarioKeys(scenario)) {
    if (!table.empty() && k.starts_with(table)) near.push_back(k);
  }
  if (near.empty()) {
    Fail(job,
         "unknown key; allowed: a key of the scenario file (see ScenarioKeys or "
         "`suspsim dump`)");
  }
  Fail(job, fmt::format("unknown key; allowed: {}", fmt::join(near, ", ")));
}

}  // namespace

std::vector<ScenarioEntry> ScenarioEntries(const Scenario& scenario) {
  Scenario copy = scenario;  // the field lists take non-const references
  EditJob job;
  Walk(copy, job);
  return std::move(job.entries);
}

std::vector<std::string> ScenarioKeys(const Scenario& scenario) {
  std::vector<std::string> keys;
  for (ScenarioEntry& entry : ScenarioEntries(scenario)) keys.push_back(std::move(entry.key));
  return keys;
}

ScenarioValue GetScenarioValue(const Scenario& scenario, std::string_view key,
                               std::string_view source) {
  Scenario copy = scenario;
  EditJob job;
  job.mode = EditJob::Mode::kGet;
  job.target = key;
  job.source = std::string(source);
  Walk(copy, job);
  if (!job.found) FailUnknown(scenario, job);
  return job.out;
}

void SetScenarioValue(Scenario& scenario, std::string_view key, const ScenarioValue& value,
                      std::string_view source) {
  EditJob job;
  job.mode = EditJob::Mode::kSet;
  job.target = key;
  job.in = &value;
  job.source = std::string(source);
  Scenario edited = scenario;  // unchanged on failure
  Walk(edited, job);
  if (!job.found) FailUnknown(scenario, job);
  edited.provenance.erase(std::string(key));
  if (key == "road.type") {  // the old road's keys are gone, and so is their provenance
    const std::vector<std::string> keys = ScenarioKeys(edited);
    std::erase_if(edited.provenance, [&keys](const auto& entry) {
      return entry.first.starts_with("road.") &&
             std::find(keys.begin(), keys.end(), entry.first) == keys.end();
    });
  }
  scenario = std::move(edited);
}

}  // namespace suspsim
