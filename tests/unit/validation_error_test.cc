// Tests of ValidationError (its message composed from the parts, the table prefix) and of the
// keys Validate(Scenario) reports: every one is the dotted key of a scenario file, so the loader
// finds its line without reading the message.
#include "suspsim/base/validation_error.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "suspsim/io/scenario_edit.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/scenario/scenario.h"

namespace suspsim {
namespace {

using Form = ValidationError::Form;

TEST(ValidationErrorTest, ComposesTheMessageFromItsParts) {
  const ValidationError requirement("k1_per_s", "-5", "must be finite and > 0");
  EXPECT_STREQ(requirement.what(), "k1_per_s = -5: must be finite and > 0");
  EXPECT_EQ(requirement.key(), "k1_per_s");
  EXPECT_EQ(requirement.value(), "-5");
  EXPECT_EQ(requirement.problem(), "must be finite and > 0");
  EXPECT_EQ(requirement.Detail(), "value -5: must be finite and > 0");

  const ValidationError clause({.key = "end_s",
                                .value = "5",
                                .problem = "is not after start_s = 10",
                                .form = Form::kClause,
                                .owner = "faults"});
  EXPECT_STREQ(clause.what(), "faults.end_s = 5 is not after start_s = 10");
  EXPECT_EQ(clause.Detail(), "value 5 is not after start_s = 10");

  const ValidationError no_value("sensors", "", "noise and delay act on sampled measurements");
  EXPECT_STREQ(no_value.what(), "sensors: noise and delay act on sampled measurements");
  EXPECT_EQ(no_value.Detail(), "noise and delay act on sampled measurements");

  const ValidationError whole_table({.problem = "empty", .owner = "simulation"});
  EXPECT_STREQ(whole_table.what(), "simulation: empty");

  // Every catch of std::invalid_argument keeps working.
  EXPECT_THROW(throw requirement, std::invalid_argument);
}

TEST(ValidationErrorTest, PrefixNamesTheEnclosingTableAndDropsTheOwner) {
  const ValidationError e({.key = "length_m",
                           .value = "0",
                           .problem = "is invalid; allowed: finite and > 0",
                           .form = Form::kClause,
                           .owner = "BumpRoad"});
  EXPECT_STREQ(e.what(), "BumpRoad.length_m = 0 is invalid; allowed: finite and > 0");
  const ValidationError up = e.WithPrefix("road");
  EXPECT_EQ(up.key(), "road.length_m");
  EXPECT_EQ(up.owner(), "");
  EXPECT_EQ(up.form(), Form::kClause);
  EXPECT_STREQ(up.what(), "road.length_m = 0 is invalid; allowed: finite and > 0");
  EXPECT_EQ(up.Detail(), e.Detail());

  EXPECT_EQ(ValidationError("[1]", "", "overlaps").WithPrefix("faults.pitch").key(),
            "faults.pitch[1]");
  EXPECT_EQ(ValidationError("", "", "bad").WithPrefix("sensors").key(), "sensors");
  EXPECT_EQ(ValidationError("k1", "0", "bad").WithPrefix("afppf").WithPrefix("controller").key(),
            "controller.afppf.k1");
  EXPECT_STREQ(e.WithPrefix("").what(), e.what());
}

TEST(ValidationErrorTest, ValidateInRethrowsUnderTheTable) {
  try {
    ValidateIn("controller.afppf_ftc", [] { throw ValidationError("mu_min", "0", "bad"); });
    FAIL() << "no throw";
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.key(), "controller.afppf_ftc.mu_min");
  }
  // other exceptions pass through unchanged
  EXPECT_THROW(ValidateIn("x", [] { throw std::runtime_error("io"); }), std::runtime_error);
}

/// The key of the ValidationError that Validate(s) throws ("" if none).
std::string RejectedKey(const Scenario& s) {
  try {
    Validate(s);
  } catch (const ValidationError& e) {
    return e.key();
  }
  return "";
}

TEST(ValidateScenarioTest, NamesTheFileKeyOfEveryTable) {
  const Scenario paper = BuiltinScenario("paper");
  EXPECT_EQ(RejectedKey(paper), "");
  Scenario s = paper;
  s.controller.afppf_ftc.k1_per_s = -5.0;
  EXPECT_EQ(RejectedKey(s), "controller.afppf_ftc.k1_per_s");
  s = paper;
  s.controller.afppf_ftc.pitch.beta_lower = 0.0;
  EXPECT_EQ(RejectedKey(s), "controller.afppf_ftc.pitch.beta_lower");
  s = paper;
  s.controller.backstepping_ppf.heave.delta.delta_0 = 0.001;
  EXPECT_EQ(RejectedKey(s), "controller.back_ppf.heave.delta_0");
  s = paper;
  s.faults.pitch.push_back({6.0, 7.0, 1.0, 0.0});
  EXPECT_EQ(RejectedKey(s), "faults.pitch[1]");
  s = paper;
  s.sensors.noise_std[2] = -1.0;
  EXPECT_EQ(RejectedKey(s), "sensors.noise_std.psi_rad");
  s = paper;
  s.sensors.delay_s = 0.01;  // without sampled control
  EXPECT_EQ(RejectedKey(s), "sensors");
  s = paper;
  s.metric_windows[2].name = s.metric_windows[0].name;
  EXPECT_EQ(RejectedKey(s), "metrics.windows[2].name");
  s = paper;
  s.road = Iso8608Spec{.n_max_cycle_per_m = 20.0};
  EXPECT_EQ(RejectedKey(s), "road.n_max_cycle_per_m");
}

// Every number of a scenario set to NaN is rejected at its own key, for each road type.
TEST(ValidateScenarioTest, EveryNumberIsCheckedAtItsKey) {
  for (const char* road : {"flat", "sine", "bump", "iso8608", "measured"}) {
    Scenario base = BuiltinScenario("paper");
    SetScenarioValue(base, "road.type", std::string(road));
    for (const ScenarioEntry& entry : ScenarioEntries(base)) {
      if (entry.kind != ScenarioKeyKind::kNumber) continue;
      Scenario s = base;
      SetScenarioValue(s, entry.key, std::numeric_limits<double>::quiet_NaN());
      EXPECT_EQ(RejectedKey(s), entry.key) << road;
    }
  }
}

TEST(ValidateScenarioTest, TheLoaderReportsTheKeyAtItsLine) {
  try {
    (void)LoadScenarioString(
        "name = \"x\"\n[road]\ntype = \"sine\"\n[controller]\nkind = \"afppf-ftc\"\n"
        "[controller.afppf_ftc]\nk1_per_s = -5.0\n",
        "dir/x.toml");
    FAIL() << "no throw";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.key(), "controller.afppf_ftc.k1_per_s");
    EXPECT_EQ(e.problem(), "value -5: must be finite and > 0");
    EXPECT_STREQ(e.what(),
                 "dir/x.toml:7: controller.afppf_ftc.k1_per_s: value -5: must be finite "
                 "and > 0");
  }
}

}  // namespace
}  // namespace suspsim
