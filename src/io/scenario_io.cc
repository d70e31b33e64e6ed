/// @file scenario_io.cc
/// Scenario files: the three visitors of the field lists in field_list.h (loader, saver, key
/// lister) and the validation pass that turns the ValidationError of Validate(Scenario) into
/// "FILE:LINE: key: what is wrong, what is allowed" at the line of its key. The only file that
/// includes toml++.

#include "suspsim/io/scenario_io.h"
#include "base/quoted.h"
#include "io/toml_type_name.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <type_traits>
#include <utility>
#include <variant>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "suspsim/base/validation_error.h"
#include "suspsim/io/scenario_edit.h"
#include "suspsim/scenario/field_list.h"

namespace suspsim {

// A field added to one of these aggregates must be added to its VisitFields (field_list.h)
// too; these sizes (LP64) make the build say so.
static_assert(sizeof(HalfCarParams) == 16 * sizeof(double), "update VisitFields(HalfCarParams)");
static_assert(sizeof(PlantPhysics) == 2 * sizeof(int) + 5 * sizeof(double),
              "update VisitFields(PlantPhysics)");
static_assert(sizeof(SineRoad) == 3 * sizeof(double), "update VisitFields(SineRoad)");
static_assert(sizeof(BumpRoad) == 5 * sizeof(double), "update VisitFields(BumpRoad)");
static_assert(sizeof(Iso8608Spec) == 9 * sizeof(double), "update VisitFields(Iso8608Spec)");
static_assert(sizeof(FaultWindow) == 4 * sizeof(double), "update VisitFields(FaultWindow)");
static_assert(sizeof(FaultSchedule) == 4 * sizeof(std::vector<FaultWindow>),
              "update VisitFields(FaultSchedule)");
static_assert(sizeof(PerformanceEnvelope) == 7 * sizeof(double),
              "update VisitFields(PerformanceEnvelope)");
static_assert(sizeof(BacksteppingGains) == 2 * sizeof(double),
              "update VisitFields(BacksteppingGains)");
static_assert(sizeof(BacksteppingPpfGains) == 16 * sizeof(double),
              "update VisitFields(BacksteppingPpfGains)");
static_assert(sizeof(AdaptiveFuzzyPpfGains) == 22 * sizeof(double),
              "update VisitFields(AdaptiveFuzzyPpfGains)");
static_assert(sizeof(AfppfFtcGains) == 34 * sizeof(double), "update VisitFields(AfppfFtcGains)");
static_assert(sizeof(SimulationConfig) == 11 * sizeof(double),
              "update VisitFields(SimulationConfig)");
static_assert(sizeof(ActuatorConfig) == 5 * sizeof(double), "update VisitFields(ActuatorConfig)");
static_assert(sizeof(SensorConfig) ==
                  19 * sizeof(double) + sizeof(VehicleSensorConfig),  // enum padded
              "update VisitFields(SensorConfig)");
static_assert(sizeof(VehicleSensorConfig) == 18 * sizeof(double) + sizeof(double),
              "update VisitFields(VehicleSensorConfig)");
static_assert(sizeof(EstimatorConfig) == 5 * sizeof(double), "update VisitFields(EstimatorConfig)");
static_assert(std::variant_size_v<RoadConfig> == kRoadTypeNames.size(),
              "update kRoadTypeNames and VisitFields of the new road");

namespace {

std::string Compose(const std::string& file, long line, const std::string& key,
                    std::string_view problem) {
  std::string out = file;
  if (line > 0) out += fmt::format(":{}", line);
  out += ": ";
  if (!key.empty()) out += key + ": ";
  out += problem;
  return out;
}

std::string Dotted(std::string_view prefix, std::string_view key) {
  if (prefix.empty()) return std::string(key);
  return fmt::format("{}.{}", prefix, key);
}

using detail::Quoted;

/// Shortest representation that reads back to the same double, always a TOML float.
std::string FormatDouble(double x) {
  std::string s = fmt::format("{}", x);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

template <class T>
std::string JoinNames(std::span<const NamedValue<T>> names) {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += ", ";
    out += n.name;
  }
  return out;
}

std::string JoinNames(std::span<const std::string_view> names) {
  return fmt::format("{}", fmt::join(names, ", "));
}

template <class Var, std::size_t... I>
Var MakeAlternative(std::size_t index, std::index_sequence<I...>) {
  Var v;
  ((index == I ? static_cast<void>(v.template emplace<I>()) : static_cast<void>(0)), ...);
  return v;
}

// ---- loading ------------------------------------------------------------------------------

struct LoadContext {
  std::string file;                ///< as given, for messages
  std::filesystem::path base_dir;  ///< anchors relative paths
  std::map<std::string, std::string>* provenance{nullptr};
  std::map<std::string, long> lines;  ///< dotted key -> line, for every key read
};

[[noreturn]] void Fail(const LoadContext& c, long line, std::string_view key,
                       std::string_view problem) {
  throw ScenarioError(c.file, line, std::string(key), problem);
}

long LineOf(const toml::source_region& source, long fallback) {
  return source.begin.line > 0 ? static_cast<long>(source.begin.line) : fallback;
}

using detail::TypeName;

constexpr std::string_view kNumberAllowed =
    "allowed: a number, or { value = NUMBER, source = \"paper\"|\"assumed\"|\"measured\" }";

/// Visits one TOML table: reads the keys the field list names and remembers them, so that
/// CheckUnknownKeys can reject every other key.
class Loader {
 public:
  static constexpr bool kLoading = true;

  Loader(LoadContext& context, const toml::table& table, std::string path, long line)
      : context_(context), table_(table), path_(std::move(path)), line_(line) {}

  void Number(std::string_view key, double& out, FieldNeed need = FieldNeed::kOptional) {
    const toml::node* node = Find(key);
    const std::string dotted = Dotted(path_, key);
    if (node == nullptr) {
      if (need == FieldNeed::kRequired) Missing(dotted, "a number");
      return;
    }
    out = ReadNumber(*node, dotted);
  }

  template <class T>
  void Integer(std::string_view key, T& out, FieldNeed need = FieldNeed::kOptional) {
    static_assert(std::is_integral_v<T>);
    const toml::node* node = Find(key);
    const std::string dotted = Dotted(path_, key);
    constexpr auto kMax = std::min<std::uintmax_t>(std::numeric_limits<T>::max(),
                                                   std::numeric_limits<std::int64_t>::max());
    const std::string range =
        fmt::format("an integer from {} to {}", std::numeric_limits<T>::min(), kMax);
    if (node == nullptr) {
      if (need == FieldNeed::kRequired) Missing(dotted, range);
      return;
    }
    const toml::node& value = Untag(*node, dotted);
    const long line = LineOf(value.source(), line_);
    const auto* integer = value.as_integer();
    if (integer == nullptr) {
      Fail(context_, line, dotted,
           fmt::format("expected an integer, found {}; allowed: {}", TypeName(value), range));
    }
    const std::int64_t v = integer->get();
    if (!std::in_range<T>(v)) {
      Fail(context_, line, dotted, fmt::format("value {} is out of range; allowed: {}", v, range));
    }
    out = static_cast<T>(v);
  }

  void Text(std::string_view key, std::string& out, FieldNeed need = FieldNeed::kOptional) {
    const toml::node* node = Find(key);
    const std::string dotted = Dotted(path_, key);
    if (node == nullptr) {
      if (need == FieldNeed::kRequired) Missing(dotted, "a string");
      return;
    }
    out = ReadString(*node, dotted, "a string");
  }

  void Path(std::string_view key, std::filesystem::path& out,
            FieldNeed need = FieldNeed::kOptional) {
    const toml::node* node = Find(key);
    const std::string dotted = Dotted(path_, key);
    constexpr std::string_view kAllowed =
        "a file path, absolute or relative to the scenario file's folder";
    if (node == nullptr) {
      if (need == FieldNeed::kRequired) Missing(dotted, kAllowed);
      return;
    }
    const std::string text = ReadString(*node, dotted, kAllowed);
    if (text.empty()) {
      Fail(context_, LineOf(node->source(), line_), dotted,
           fmt::format("empty path; allowed: {}", kAllowed));
    }
    std::filesystem::path p(text);
    if (p.is_relative()) p = context_.base_dir / p;
    out = p.lexically_normal();
  }

  template <class T>
  void Choice(std::string_view key, T& out, std::span<const NamedValue<T>> names,
              FieldNeed need = FieldNeed::kOptional) {
    const toml::node* node = Find(key);
    const std::string dotted = Dotted(path_, key);
    const std::string allowed = fmt::format("one of {}", JoinNames(names));
    if (node == nullptr) {
      if (need == FieldNeed::kRequired) Missing(dotted, allowed);
      return;
    }
    const std::string text = ReadString(*node, dotted, allowed);
    for (const auto& n : names) {
      if (n.name == text) {
        out = n.value;
        return;
      }
    }
    Fail(context_, LineOf(node->source(), line_), dotted,
         fmt::format("{} is not allowed; allowed: {}", Quoted(text), allowed));
  }

  template <class F>
  void Table(std::string_view key, F&& fields) {
    const std::string dotted = Dotted(path_, key);
    const toml::table* table = &EmptyTable();
    long line = line_;
    if (const toml::node* node = Find(key)) {
      table = node->as_table();
      line = LineOf(node->source(), line_);
      if (table == nullptr) {
        Fail(context_, line, dotted,
             fmt::format("expected a table, found {}; allowed: a table ([{}])", TypeName(*node),
                         dotted));
      }
    }
    Loader sub(context_, *table, dotted, line);
    if constexpr (std::is_invocable_v<F&, Loader&>) {
      fields(sub);
    } else {
      VisitFields(fields, sub);
    }
    sub.CheckUnknownKeys();
  }

  template <class T>
  void TableArray(std::string_view key, std::vector<T>& out) {
    const toml::node* node = Find(key);
    if (node == nullptr) return;
    const std::string dotted = Dotted(path_, key);
    const long line = LineOf(node->source(), line_);
    const toml::array* array = node->as_array();
    if (array == nullptr) {
      Fail(context_, line, dotted,
           fmt::format("expected an array of tables, found {}; allowed: [[{}]] tables or an "
                       "array of inline tables",
                       TypeName(*node), dotted));
    }
    out.clear();
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node& element = *array->get(i);
      const std::string item = fmt::format("{}[{}]", dotted, i);
      const long item_line = LineOf(element.source(), line);
      context_.lines[item] = item_line;
      const toml::table* table = element.as_table();
      if (table == nullptr) {
        Fail(context_, item_line, item,
             fmt::format("expected a table, found {}; allowed: a table", TypeName(element)));
      }
      T value{};
      Loader sub(context_, *table, item, item_line);
      VisitFields(value, sub);
      sub.CheckUnknownKeys();
      out.push_back(std::move(value));
    }
  }

  /// Every key of the table as a number, in the file's order.
  void NumberMap(std::string_view key, std::vector<PluginParam>& out) {
    const toml::node* node = Find(key);
    if (node == nullptr) return;
    const std::string dotted = Dotted(path_, key);
    const long line = LineOf(node->source(), line_);
    const toml::table* table = node->as_table();
    if (table == nullptr) {
      Fail(context_, line, dotted,
           fmt::format("expected a table, found {}; allowed: a table of numbers ([{}])",
                       TypeName(*node), dotted));
    }
    std::vector<std::pair<long, std::string>> keys;  // toml++ keeps them sorted, not in order
    for (auto&& [k, v] : *table) keys.emplace_back(LineOf(k.source(), line), std::string(k.str()));
    std::stable_sort(keys.begin(), keys.end());
    out.clear();
    Loader sub(context_, *table, dotted, line);
    for (const auto& [key_line, name] : keys) {
      PluginParam p{name, 0.0};
      sub.Number(name, p.value, FieldNeed::kRequired);
      out.push_back(std::move(p));
    }
  }

  template <std::size_t N>
  void NamedArray(std::string_view key, std::array<double, N>& out,
                  std::span<const std::string_view> names) {
    const toml::node* node = Find(key);
    if (node == nullptr) return;
    const std::string dotted = Dotted(path_, key);
    const long line = LineOf(node->source(), line_);
    const std::string allowed =
        fmt::format("allowed: a table with keys {}, or an array of {} numbers in that order",
                    JoinNames(names), N);
    if (const toml::table* table = node->as_table()) {
      Loader sub(context_, *table, dotted, line);
      for (std::size_t i = 0; i < N; ++i) sub.Number(names[i], out[i]);
      sub.CheckUnknownKeys();
    } else if (const toml::array* array = node->as_array()) {
      if (array->size() != N) {
        Fail(context_, line, dotted,
             fmt::format("expected {} numbers, found {}; {}", N, array->size(), allowed));
      }
      for (std::size_t i = 0; i < N; ++i) {
        const std::string item = Dotted(dotted, names[i]);
        context_.lines[item] = LineOf(array->get(i)->source(), line);
        out[i] = ReadNumber(*array->get(i), item);
      }
    } else {
      Fail(context_, line, dotted,
           fmt::format("expected a table or an array, found {}; {}", TypeName(*node), allowed));
    }
  }

  template <class... A>
  void Variant(std::string_view key, std::variant<A...>& out,
               std::span<const std::string_view> names, FieldNeed need = FieldNeed::kOptional) {
    const toml::node* node = Find(key);
    const std::string dotted = Dotted(path_, key);
    const std::string allowed = fmt::format("one of {}", JoinNames(names));
    std::size_t index = out.index();
    if (node == nullptr) {
      if (need == FieldNeed::kRequired) Missing(dotted, allowed);
    } else {
      const std::string text = ReadString(*node, dotted, allowed);
      const auto it = std::find(names.begin(), names.end(), text);
      if (it == names.end()) {
        Fail(context_, LineOf(node->source(), line_), dotted,
             fmt::format("{} is not allowed; allowed: {}", Quoted(text), allowed));
      }
      index = static_cast<std::size_t>(it - names.begin());
    }
    if (index != out.index()) {
      out = MakeAlternative<std::variant<A...>>(index, std::index_sequence_for<A...>{});
    }
    std::visit([this](auto& alternative) { VisitFields(alternative, *this); }, out);
  }

  /// Rejects every key of the table the field list did not ask for (the first by line).
  void CheckUnknownKeys() const {
    const toml::key* unknown = nullptr;
    long unknown_line = 0;
    for (auto&& [k, v] : table_) {
      if (std::find(asked_.begin(), asked_.end(), k.str()) != asked_.end()) continue;
      const long line = LineOf(k.source(), LineOf(v.source(), line_));
      if (unknown == nullptr || line < unknown_line) {
        unknown = &k;
        unknown_line = line;
      }
    }
    if (unknown == nullptr) return;
    Fail(context_, unknown_line, Dotted(path_, unknown->str()),
         asked_.empty() ? std::string("unknown key; allowed: no keys here")
                        : fmt::format("unknown key; allowed: {}", fmt::join(asked_, ", ")));
  }

 private:
  static const toml::table& EmptyTable() {
    static const toml::table empty;
    return empty;
  }

  const toml::node* Find(std::string_view key) {
    if (std::find(asked_.begin(), asked_.end(), key) == asked_.end()) {
      asked_.emplace_back(key);
    }
    const toml::node* node = table_.get(key);
    if (node != nullptr) context_.lines[Dotted(path_, key)] = LineOf(node->source(), line_);
    return node;
  }

  [[noreturn]] void Missing(const std::string& dotted, std::string_view allowed) const {
    Fail(context_, line_, dotted, fmt::format("missing required key; allowed: {}", allowed));
  }

  std::string ReadString(const toml::node& node, const std::string& dotted,
                         std::string_view allowed) const {
    const auto* s = node.as_string();
    if (s == nullptr) {
      Fail(context_, LineOf(node.source(), line_), dotted,
           fmt::format("expected a string, found {}; allowed: {}", TypeName(node), allowed));
    }
    return s->get();
  }

  /// A value written as { value = ..., source = "..." }: records the provenance and returns
  /// the value node; any other node is returned as it is.
  const toml::node& Untag(const toml::node& node, const std::string& dotted) const {
    const toml::table* tagged = node.as_table();
    if (tagged == nullptr) return node;
    const long line = LineOf(node.source(), line_);
    for (auto&& [k, v] : *tagged) {
      if (k.str() != "value" && k.str() != "source") {
        Fail(context_, LineOf(k.source(), line), Dotted(dotted, k.str()),
             fmt::format("unknown key; {}", kNumberAllowed));
      }
    }
    const toml::node* value = tagged->get("value");
    const toml::node* source = tagged->get("source");
    if (value == nullptr || source == nullptr) {
      Fail(context_, line, Dotted(dotted, value == nullptr ? "value" : "source"),
           fmt::format("missing in a tagged value; {}", kNumberAllowed));
    }
    const std::string source_text =
        ReadString(*source, Dotted(dotted, "source"), JoinNames(kProvenanceSources));
    if (std::find(kProvenanceSources.begin(), kProvenanceSources.end(), source_text) ==
        kProvenanceSources.end()) {
      Fail(context_, LineOf(source->source(), line), Dotted(dotted, "source"),
           fmt::format("{} is not a provenance; allowed: one of {}", Quoted(source_text),
                       JoinNames(kProvenanceSources)));
    }
    if (value->is_table()) {
      Fail(context_, LineOf(value->source(), line), Dotted(dotted, "value"),
           fmt::format("expected a number, found a table; {}", kNumberAllowed));
    }
    (*context_.provenance)[dotted] = source_text;
    return *value;
  }

  double ReadNumber(const toml::node& node, const std::string& dotted) const {
    const toml::node& value = Untag(node, dotted);
    if (const auto* i = value.as_integer()) return static_cast<double>(i->get());
    if (const auto* f = value.as_floating_point()) return f->get();
    Fail(context_, LineOf(value.source(), line_), dotted,
         fmt::format("expected a number, found {}; {}", TypeName(value), kNumberAllowed));
  }

  LoadContext& context_;
  const toml::table& table_;
  std::string path_;
  long line_;
  std::vector<std::string> asked_;  ///< keys the field list named, in order
};

// ---- validation ---------------------------------------------------------------------------

/// Line of `key`, or of the nearest enclosing key or table that the file has.
long LineFor(const LoadContext& c, std::string key) {
  while (!key.empty()) {
    if (const auto it = c.lines.find(key); it != c.lines.end()) return it->second;
    const std::size_t cut = key.find_last_of(".[");
    key.resize(cut == std::string::npos ? 0 : cut);
  }
  return 1;
}

/// Every range and consistency check, each reported at its key: Validate(Scenario) names the
/// file key of what it rejects, whose line the loader has. Then what only a file has: a name,
/// and the measured road's CSV.
void ValidateLoaded(const Scenario& s, const LoadContext& c) {
  if (s.name.empty()) {
    Fail(c, LineFor(c, "name"), "name", "empty name; allowed: a non-empty string");
  }
  try {
    Validate(s);
  } catch (const ValidationError& e) {
    Fail(c, LineFor(c, e.key()), e.key(), e.Detail());
  } catch (const std::invalid_argument& e) {
    Fail(c, 0, "", e.what());  // not a key's problem: at least the file is named
  }
  if (const auto* measured = std::get_if<MeasuredRoadConfig>(&s.road)) {
    // the full car reads a second height column as its right track
    const bool two_tracks = s.model == VehicleModelKind::kFull;
    try {
      if (two_tracks) {
        (void)LoadMeasuredTracks(measured->csv_path, measured->speed_m_per_s, WheelbaseOf(s),
                                 measured->spacing_m);
      } else {
        (void)LoadMeasuredRoad(measured->csv_path, measured->speed_m_per_s, WheelbaseOf(s),
                               measured->spacing_m);
      }
    } catch (const std::exception& e) {
      Fail(c, LineFor(c, "road.csv_path"), "road.csv_path",
           fmt::format("{}; allowed: a readable CSV file of {} rows", e.what(),
                       two_tracks ? "distance_m,height_m or distance_m,left_height_m,right_height_m"
                                  : "distance_m,height_m"));
    }
  }
}

/// What a file that leaves a key out gets: the paper's nominal values (docs/scenario_format.md).
Scenario LoadingDefaults() {
  const Scenario paper = BuiltinScenario("paper");
  Scenario s;
  s.nominal = paper.nominal;
  s.truth = paper.nominal;  // and then, key by key, plant.nominal (see VisitFields)
  s.arms = paper.arms;
  s.controller.backstepping = paper.controller.backstepping;
  s.controller.backstepping_ppf = paper.controller.backstepping_ppf;
  s.controller.afppf = paper.controller.afppf;
  s.simulation = paper.simulation;
  s.initial_state = paper.initial_state;
  s.heave_envelope = paper.heave_envelope;
  s.pitch_envelope = paper.pitch_envelope;
  return s;
}

// ---- saving -------------------------------------------------------------------------------

/// A TOML table being written, in field-list order.
struct OutTable {
  struct Child {
    std::string key;
    bool is_array{false};  ///< [[key]] elements rather than one [key]
    std::vector<OutTable> tables;
  };
  std::vector<std::pair<std::string, std::string>> scalars;  ///< key, rendered value
  std::vector<Child> children;
};

/// A TOML key as written: bare when it can be (letters, digits, '_' and '-'), else quoted.
std::string BareOrQuoted(const std::string& key) {
  const bool bare = !key.empty() && std::all_of(key.begin(), key.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) != 0 || ch == '_' || ch == '-';
  });
  return bare ? key : Quoted(key);
}

class Saver {
 public:
  static constexpr bool kLoading = false;
  static constexpr bool kWritesFile = true;

  Saver(const std::map<std::string, std::string>& provenance, OutTable& out, std::string path)
      : provenance_(provenance), out_(out), path_(std::move(path)) {}

  void Number(std::string_view key, double& value, FieldNeed = FieldNeed::kOptional) {
    Put(key, Tagged(key, FormatDouble(value)));
  }
  template <class T>
  void Integer(std::string_view key, T& value, FieldNeed = FieldNeed::kOptional) {
    Put(key, Tagged(key, fmt::format("{}", value)));
  }
  void Text(std::string_view key, std::string& value, FieldNeed = FieldNeed::kOptional) {
    Put(key, Quoted(value));
  }
  void Path(std::string_view key, std::filesystem::path& value, FieldNeed = FieldNeed::kOptional) {
    // an empty path is one not set (a file cannot say ""), as controller.plugin.path without
    // a plugin
    if (!value.empty()) Put(key, Quoted(value.generic_string()));
  }
  template <class T>
  void Choice(std::string_view key, T& value, std::span<const NamedValue<T>> names,
              FieldNeed = FieldNeed::kOptional) {
    for (const auto& n : names) {
      if (n.value == value) {
        Put(key, Quoted(n.name));
        return;
      }
    }
    throw std::invalid_argument(fmt::format("{}: the value has no name; allowed: {}",
                                            Dotted(path_, key), JoinNames(names)));
  }
  template <class F>
  void Table(std::string_view key, F&& fields) {
    out_.children.push_back({std::string(key), false, std::vector<OutTable>(1)});
    Saver sub(provenance_, out_.children.back().tables.front(), Dotted(path_, key));
    if constexpr (std::is_invocable_v<F&, Saver&>) {
      fields(sub);
    } else {
      VisitFields(fields, sub);
    }
  }
  template <class T>
  void TableArray(std::string_view key, std::vector<T>& values) {
    if (values.empty()) {
      Put(key, "[]");
      return;
    }
    out_.children.push_back({std::string(key), true, std::vector<OutTable>(values.size())});
    OutTable::Child& child = out_.children.back();
    for (std::size_t i = 0; i < values.size(); ++i) {
      Saver sub(provenance_, child.tables[i], fmt::format("{}[{}]", Dotted(path_, key), i));
      VisitFields(values[i], sub);
    }
  }
  void NumberMap(std::string_view key, std::vector<PluginParam>& values) {
    Table(key, [&](Saver& sub) {
      for (PluginParam& p : values) sub.Number(BareOrQuoted(p.key), p.value);
    });
  }
  template <std::size_t N>
  void NamedArray(std::string_view key, std::array<double, N>& values,
                  std::span<const std::string_view> names) {
    Table(key, [&](Saver& sub) {
      for (std::size_t i = 0; i < N; ++i) sub.Number(names[i], values[i]);
    });
  }
  template <class... A>
  void Variant(std::string_view key, std::variant<A...>& value,
               std::span<const std::string_view> names, FieldNeed = FieldNeed::kOptional) {
    Put(key, Quoted(names[value.index()]));
    std::visit([this](auto& alternative) { VisitFields(alternative, *this); }, value);
  }

 private:
  void Put(std::string_view key, std::string rendered) {
    out_.scalars.emplace_back(std::string(key), std::move(rendered));
  }
  std::string Tagged(std::string_view key, std::string rendered) const {
    const auto it = provenance_.find(Dotted(path_, key));
    if (it == provenance_.end()) return rendered;
    return fmt::format("{{ value = {}, source = {} }}", rendered, Quoted(it->second));
  }

  const std::map<std::string, std::string>& provenance_;
  OutTable& out_;
  std::string path_;
};

void Emit(const OutTable& table, const std::string& path, bool array_element, std::string& out) {
  if (!path.empty() && (array_element || !table.scalars.empty())) {
    if (!out.empty()) out += '\n';
    out += array_element ? fmt::format("[[{}]]\n", path) : fmt::format("[{}]\n", path);
  }
  for (const auto& [key, value] : table.scalars) out += fmt::format("{} = {}\n", key, value);
  for (const OutTable::Child& child : table.children) {
    const std::string child_path = path.empty() ? child.key : fmt::format("{}.{}", path, child.key);
    for (const OutTable& t : child.tables) Emit(t, child_path, child.is_array, out);
  }
}

}  // namespace

ScenarioError::ScenarioError(std::string file, long line, std::string key, std::string_view problem)
    : std::runtime_error(Compose(file, line, key, problem)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      problem_(problem) {}

Scenario LoadScenarioString(std::string_view toml_text, std::string_view source_name) {
  LoadContext context;
  context.file = std::string(source_name);
  const std::filesystem::path folder = std::filesystem::path(source_name).parent_path();
  context.base_dir =
      folder.empty() ? std::filesystem::current_path() : std::filesystem::absolute(folder);

  toml::table root;
  try {
    root = toml::parse(toml_text, std::string(source_name));
  } catch (const toml::parse_error& e) {
    Fail(context, LineOf(e.source(), 1), "toml",
         fmt::format("syntax error: {}; allowed: TOML v1.0.0 (https://toml.io)", e.description()));
  }

  Scenario s = LoadingDefaults();
  context.provenance = &s.provenance;
  Loader loader(context, root, "", 1);
  VisitFields(s, loader);
  loader.CheckUnknownKeys();
  if (!context.lines.contains("metrics.windows")) {
    s.metric_windows = {TimeWindow{"all", 0.0, s.simulation.duration_s}};
  }
  ValidateLoaded(s, context);
  return s;
}

Scenario LoadScenarioFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ScenarioError(file, 0, "", "is a folder; allowed: a readable TOML file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(file, 0, "", "cannot open; allowed: a readable TOML file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(file, 0, "", "read error; allowed: a readable TOML file");
  return LoadScenarioString(text.str(), file);
}

std::string SaveScenarioToString(const Scenario& scenario) {
  Scenario copy = scenario;  // the field lists take non-const references
  OutTable root;
  Saver saver(copy.provenance, root, "");
  VisitFields(copy, saver);
  std::string out = "# suspsim scenario, fully resolved (format: docs/scenario_format.md)\n";
  Emit(root, "", false, out);
  return out;
}

Scenario ResolveScenario(std::string_view name_or_file) {
  for (std::string_view name : BuiltinScenarioNames()) {
    if (name == name_or_file) return BuiltinScenario(name);
  }
  const std::filesystem::path path(name_or_file);
  std::error_code ec;
  if (path.extension() == ".toml" || std::filesystem::exists(path, ec)) {
    return LoadScenarioFile(path);
  }
  throw std::invalid_argument(fmt::format(
      "scenario '{}' is neither a built-in name nor a file; allowed: {} or a .toml file",
      name_or_file, fmt::join(BuiltinScenarioNames(), ", ")));
}

std::vector<std::pair<std::string, double>> ScenarioNumericValues(const Scenario& scenario) {
  std::vector<std::pair<std::string, double>> values;
  for (ScenarioEntry& entry : ScenarioEntries(scenario)) {
    if (entry.kind == ScenarioKeyKind::kNumber || entry.kind == ScenarioKeyKind::kInteger) {
      values.emplace_back(std::move(entry.key), std::get<double>(entry.value));
    }
  }
  return values;
}

std::vector<std::string> ScenarioNumericKeys(const Scenario& scenario) {
  std::vector<std::string> keys;
  for (auto& [key, value] : ScenarioNumericValues(scenario)) keys.push_back(std::move(key));
  return keys;
}

std::map<std::string, std::string> ScenarioProvenance(const Scenario& scenario) {
  std::map<std::string, std::string> out;
  for (const std::string& key : ScenarioNumericKeys(scenario)) {
    if (const auto it = scenario.provenance.find(key); it != scenario.provenance.end()) {
      out.insert(*it);
    }
  }
  return out;
}

}  // namespace suspsim
