#include "suspsim/io/column_units.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace suspsim {
namespace {

/// The words that name a unit in the project's keys (scenario keys use more of them than the
/// trajectory columns do): a name ending with one of them carries a unit.
constexpr std::array<std::string_view, 11> kUnitWords{"m",  "rad", "s",  "s2", "N", "Nm",
                                                      "Ns", "kg",  "Hz", "m2", "m3"};

/// The unit expressions a column may end with, as written in names, and their units.
constexpr std::array<std::pair<std::string_view, std::string_view>, 12> kUnits{{
    {"m", "m"},
    {"rad", "rad"},
    {"s", "s"},
    {"N", "N"},
    {"Nm", "N m"},
    {"m_per_s", "m/s"},
    {"rad_per_s", "rad/s"},
    {"m_per_s2", "m/s^2"},
    {"rad_per_s2", "rad/s^2"},
    {"per_s", "1/s"},
    {"per_m", "1/m"},
    {"per_rad", "1/rad"},
}};

bool IsUnitWord(std::string_view word) {
  return std::find(kUnitWords.begin(), kUnitWords.end(), word) != kUnitWords.end();
}

std::vector<std::string_view> Words(std::string_view name) {
  std::vector<std::string_view> words;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = name.find('_', start);
    words.push_back(name.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) return words;
    start = end + 1;
  }
}

}  // namespace

std::optional<std::string_view> ColumnUnit(std::string_view column) {
  const std::vector<std::string_view> words = Words(column);
  // the unit expression at the end: UNIT, per UNIT or UNIT per UNIT
  std::size_t first = words.size() - 1;
  if (!IsUnitWord(words[first])) return std::string_view("1");
  if (first >= 1 && words[first - 1] == "per") {
    --first;
    if (first >= 1 && IsUnitWord(words[first - 1])) --first;
  }
  std::string expression(words[first]);
  for (std::size_t i = first + 1; i < words.size(); ++i) {
    expression += '_';
    expression += words[i];
  }
  for (const auto& [written, unit] : kUnits) {
    if (written == expression) return unit;
  }
  return std::nullopt;
}

}  // namespace suspsim
