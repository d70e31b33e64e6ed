#include "suspsim/io/scenario_edit.h"

#include <algorithm>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "suspsim/io/scenario_io.h"

namespace suspsim {
namespace {

using ::testing::HasSubstr;

bool Contains(const std::vector<std::string>& keys, std::string_view key) {
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

TEST(ScenarioEdit, KeysAreTheFileKeys) {
  const Scenario paper = BuiltinScenario("paper");
  const std::vector<std::string> keys = ScenarioKeys(paper);
  // Every numeric key of the file format, in the same order, plus text and choice keys.
  std::vector<std::string> numeric;
  for (const std::string& k : keys) {
    if (std::holds_alternative<double>(GetScenarioValue(paper, k))) numeric.push_back(k);
  }
  EXPECT_EQ(numeric, ScenarioNumericKeys(paper));
  for (std::string_view k : {"name", "plant.arms", "road.type", "controller.kind",
                             "simulation.integrator", "metrics.windows[0].name"}) {
    EXPECT_TRUE(Contains(keys, k)) << k;
  }
  EXPECT_FALSE(Contains(keys, "road.class"));  // the paper's road is a sine
}

TEST(ScenarioEdit, EntriesGiveEveryKeyWithItsKindAndValue) {
  Scenario s = BuiltinScenario("paper");
  SetScenarioValue(s, "road.type", std::string("iso8608"));
  const std::vector<ScenarioEntry> entries = ScenarioEntries(s);
  const std::vector<std::string> keys = ScenarioKeys(s);
  ASSERT_EQ(entries.size(), keys.size());
  std::vector<std::string> integers;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const ScenarioEntry& e = entries[i];
    EXPECT_EQ(e.key, keys[i]);
    EXPECT_EQ(e.value, GetScenarioValue(s, e.key)) << e.key;
    const bool number = e.kind == ScenarioKeyKind::kNumber || e.kind == ScenarioKeyKind::kInteger;
    EXPECT_EQ(std::holds_alternative<double>(e.value), number) << e.key;
    if (e.kind == ScenarioKeyKind::kInteger) integers.push_back(e.key);
  }
  EXPECT_EQ(integers, (std::vector<std::string>{"road.seed", "road.num_components", "sensors.seed",
                                                "simulation.computation_delay_periods"}));
  const auto kind_of = [&entries](std::string_view key) {
    for (const ScenarioEntry& e : entries) {
      if (e.key == key) return e.kind;
    }
    ADD_FAILURE() << "no key " << key;
    return ScenarioKeyKind::kNumber;
  };
  EXPECT_EQ(kind_of("name"), ScenarioKeyKind::kText);
  EXPECT_EQ(kind_of("road.type"), ScenarioKeyKind::kChoice);
  EXPECT_EQ(kind_of("road.class"), ScenarioKeyKind::kChoice);
  EXPECT_EQ(kind_of("controller.kind"), ScenarioKeyKind::kChoice);
  EXPECT_EQ(kind_of("road.speed_m_per_s"), ScenarioKeyKind::kNumber);
  SetScenarioValue(s, "road.type", std::string("measured"));
  bool has_path = false;
  for (const ScenarioEntry& e : ScenarioEntries(s)) {
    if (e.key == "road.csv_path") has_path = e.kind == ScenarioKeyKind::kPath;
  }
  EXPECT_TRUE(has_path);
}

TEST(ScenarioEdit, EveryNumericKeyIsWrittenWhereTheFileReadsIt) {
  // Setting a value must change exactly the value the file key names: after the edit, the
  // saved and reloaded scenario carries the new value under that key and nothing else moved.
  const Scenario paper = BuiltinScenario("paper");
  const auto before = ScenarioNumericValues(paper);
  for (std::size_t i = 0; i < before.size(); ++i) {
    Scenario s = paper;
    const double changed = before[i].second + 1.0;
    SetScenarioValue(s, before[i].first, changed);
    const auto after = ScenarioNumericValues(s);
    ASSERT_EQ(after.size(), before.size());
    for (std::size_t j = 0; j < after.size(); ++j) {
      EXPECT_EQ(after[j].second, i == j ? changed : before[j].second)
          << "set " << before[i].first << ", read " << after[j].first;
    }
    EXPECT_EQ(std::get<double>(GetScenarioValue(s, before[i].first)), changed);
  }
}

TEST(ScenarioEdit, ChoicesAndRoadTypeByName) {
  Scenario s = BuiltinScenario("paper");
  SetScenarioValue(s, "controller.kind", std::string("afppf"));
  EXPECT_EQ(s.controller.kind, ControllerKind::kAfppf);
  SetScenarioValue(s, "simulation.integrator", std::string("rk4"));
  EXPECT_EQ(s.simulation.integrator, IntegratorKind::kRungeKutta4);

  SetScenarioValue(s, "road.type", std::string("iso8608"));
  ASSERT_TRUE(std::holds_alternative<Iso8608Spec>(s.road));
  EXPECT_EQ(std::get<Iso8608Spec>(s.road), Iso8608Spec{});  // a new type starts from defaults
  SetScenarioValue(s, "road.class", std::string("D"));
  SetScenarioValue(s, "road.seed", 17.0);
  EXPECT_EQ(std::get<Iso8608Spec>(s.road).road_class, 'D');
  EXPECT_EQ(std::get<Iso8608Spec>(s.road).seed, 17u);
  SetScenarioValue(s, "road.type", std::string("iso8608"));  // same type: values kept
  EXPECT_EQ(std::get<Iso8608Spec>(s.road).seed, 17u);
  EXPECT_NO_THROW(Validate(s));
  // The edited scenario is a valid file.
  EXPECT_EQ(LoadScenarioString(SaveScenarioToString(s), "edited.toml"), s);
}

TEST(ScenarioEdit, TableArraysByIndex) {
  Scenario s = BuiltinScenario("paper");
  ASSERT_FALSE(s.faults.heave.empty());
  SetScenarioValue(s, "faults.heave[0].effectiveness", 0.3);
  EXPECT_EQ(s.faults.heave[0].effectiveness, 0.3);
  EXPECT_THROW(SetScenarioValue(s, "faults.heave[9].effectiveness", 0.3), ScenarioError);
}

TEST(ScenarioEdit, SettingDropsTheProvenanceOfThatKeyOnly) {
  Scenario s = BuiltinScenario("paper");
  const std::string key = "plant.truth.sprung_mass_kg";
  ASSERT_TRUE(s.provenance.contains(key));
  const std::size_t entries = s.provenance.size();
  SetScenarioValue(s, key, 760.0);
  EXPECT_FALSE(s.provenance.contains(key));
  EXPECT_EQ(s.provenance.size(), entries - 1);
}

TEST(ScenarioEdit, ErrorsNameTheKeyAndWhatIsAllowed) {
  const Scenario paper = BuiltinScenario("paper");
  Scenario s = paper;
  auto message = [&](std::string_view key, const ScenarioValue& v) {
    try {
      SetScenarioValue(s, key, v, "study.toml");
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.key(), key);
      EXPECT_EQ(e.file(), "study.toml");
      return std::string(e.what());
    }
    ADD_FAILURE() << key << " was accepted";
    return std::string();
  };
  EXPECT_THAT(message("plant.truth.sprung_mas_kg", 1.0),
              HasSubstr("study.toml: plant.truth.sprung_mas_kg: unknown key; allowed: "
                        "plant.truth.sprung_mass_kg, "));
  EXPECT_THAT(message("nonsense", 1.0), HasSubstr("unknown key; allowed: a key of the scenario"));
  EXPECT_THAT(message("plant.truth.sprung_mass_kg", std::string("heavy")),
              HasSubstr("text for a number key; allowed: a number"));
  EXPECT_THAT(message("controller.kind", 2.0), HasSubstr("a number for a text key"));
  EXPECT_THAT(message("controller.kind", std::string("pid")),
              HasSubstr("unknown name 'pid'; allowed: one of passive, backstepping"));
  EXPECT_THAT(message("road.type", std::string("gravel")),
              HasSubstr("allowed: one of flat, sine, bump, iso8608, measured"));
  s.road = Iso8608Spec{};
  EXPECT_THAT(message("road.seed", 1.5), HasSubstr("1.5 is not an integer in range; allowed: "
                                                   "an integer in [0, 18446744073709551615]"));
  EXPECT_THAT(message("road.seed", -1.0), HasSubstr("not an integer in range"));
  EXPECT_THAT(message("road.seed", 18446744073709551616.0), HasSubstr("not an integer in range"));
  EXPECT_THAT(message("road.num_components", 3e9), HasSubstr("not an integer in range"));
  // A failed edit leaves the scenario as it was.
  s = paper;
  EXPECT_THROW(SetScenarioValue(s, "controller.kind", std::string("pid")), ScenarioError);
  EXPECT_EQ(s, paper);
}

}  // namespace
}  // namespace suspsim
