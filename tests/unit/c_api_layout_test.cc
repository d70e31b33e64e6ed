// The C structs of controller_c.h declare their fields in field-list order under the field-list
// keys (field_list.h), sub-tables in place: src/c_api/c_api_convert.cc copies them through the
// field lists as flat arrays of doubles, so a field renamed or moved on one side only would
// swap values silently. This reads the header and holds both sides to the same names in the same
// order.

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "suspsim/controller_c.h"
#include "suspsim/scenario/field_list.h"

namespace suspsim {
namespace {

/// The keys of one table of a field list, sub-tables by their key (not expanded).
class TopKeys {
 public:
  static constexpr bool kLoading = false;
  void Number(std::string_view key, double&, FieldNeed = FieldNeed::kOptional) {
    keys.emplace_back(key);
  }
  template <class T>
  void Table(std::string_view key, T&) {
    keys.emplace_back(key);
  }
  std::vector<std::string> keys;
};

template <class T>
std::vector<std::string> KeysOf() {
  T value;
  TopKeys lister;
  VisitFields(value, lister);
  return lister.keys;
}

/// The name of a declaration line `TYPE NAME;` (leading spaces, anything after the ';'
/// ignored), or "" for any other line. (No std::regex: g++ 12 warns inside <regex> under -O1
/// with the sanitizers, and the warnings are errors.)
std::string DeclaredName(const std::string& line) {
  const auto is_word = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  };
  const auto is_space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  std::size_t i = 0;
  while (i < line.size() && is_space(line[i])) ++i;
  const std::size_t type_begin = i;
  while (i < line.size() && is_word(line[i])) ++i;
  if (i == type_begin || i == line.size() || !is_space(line[i])) return "";
  while (i < line.size() && is_space(line[i])) ++i;
  const std::size_t name_begin = i;
  while (i < line.size() && is_word(line[i])) ++i;
  const std::size_t name_end = i;
  while (i < line.size() && is_space(line[i])) ++i;
  if (name_end == name_begin || i == line.size() || line[i] != ';') return "";
  return line.substr(name_begin, name_end - name_begin);
}

/// The field names of `typedef struct NAME { ... } NAME;` in controller_c.h, in order.
std::vector<std::string> CFields(const std::string& header, const std::string& name) {
  const std::string open = "typedef struct " + name + " {";
  const std::size_t begin = header.find(open);
  if (begin == std::string::npos) return {};
  const std::size_t end = header.find("} " + name + ";", begin);
  if (end == std::string::npos) return {};
  std::istringstream body(header.substr(begin + open.size(), end - begin - open.size()));
  std::vector<std::string> names;
  for (std::string line; std::getline(body, line);) {
    if (std::string field = DeclaredName(line); !field.empty()) names.push_back(std::move(field));
  }
  return names;
}

TEST(CApiLayout, CStructsFollowTheFieldLists) {
  const std::filesystem::path path =
      std::filesystem::path(SUSPSIM_SOURCE_DIR) / "include/suspsim/controller_c.h";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::ostringstream text;
  text << in.rdbuf();
  const std::string header = text.str();
  EXPECT_EQ(CFields(header, "suspsim_half_car_params"), KeysOf<HalfCarParams>());
  EXPECT_EQ(CFields(header, "suspsim_envelope"), KeysOf<PerformanceEnvelope>());
  EXPECT_EQ(CFields(header, "suspsim_backstepping_gains"), KeysOf<BacksteppingGains>());
  EXPECT_EQ(CFields(header, "suspsim_back_ppf_gains"), KeysOf<BacksteppingPpfGains>());
  EXPECT_EQ(CFields(header, "suspsim_afppf_gains"), KeysOf<AdaptiveFuzzyPpfGains>());
  EXPECT_EQ(CFields(header, "suspsim_afppf_ftc_gains"), KeysOf<AfppfFtcGains>());
  EXPECT_EQ(KeysOf<HalfCarParams>().size(), 16U);  // the parser found something to compare
}

TEST(CApiLayout, TheCDefaultsAreTheCppDefaults) {
  suspsim_controller_config config;
  suspsim_controller_config_default(&config);
  EXPECT_EQ(config.afppf.heave.delta_0, PerformanceEnvelope{}.delta.delta_0);
  EXPECT_EQ(config.afppf_ftc.mu_min, AfppfFtcGains{}.mu_min);
  suspsim_half_car_params params;
  suspsim_half_car_params_default(&params);
  EXPECT_EQ(params.gravity_m_per_s2, HalfCarParams{}.gravity_m_per_s2);
  EXPECT_EQ(params.sprung_mass_kg, HalfCarParams{}.sprung_mass_kg);
}

}  // namespace
}  // namespace suspsim
