// ColumnUnit (column_units.h): the unit of every trajectory column, read from its name. Every
// column any run can write (the fixed ones, the physics' and the estimate's, every
// controller's signals) must get a rule, and each rule gives its unit.

#include "suspsim/io/column_units.h"

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "suspsim/control/controller_config.h"
#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/simulation/trajectory_columns.h"

namespace suspsim {
namespace {

/// Every column name the trajectory writers can emit: HalfCarColumns with both optional groups,
/// after each controller's signals.
std::set<std::string> EveryColumnName() {
  const Scenario paper = BuiltinScenario("paper");
  std::set<std::string> names;
  for (const ControllerInfo& info : ControllerCatalogue()) {
    ControllerConfig config = paper.controller;
    config.kind = info.kind;
    if (config.kind == ControllerKind::kPlugin) config.plugin.path = SUSPSIM_SKYHOOK_PLUGIN;
    const AnyController controller = MakeController(config, paper.nominal);
    std::vector<std::string> signals;
    for (std::string_view name :
         std::visit([](const auto& c) { return c.SignalNames(); }, controller)) {
      signals.emplace_back(name);
    }
    HalfCarColumns columns({}, {}, ExtraColumns{.physics = true, .estimate = true});
    columns.SetSignalNames(signals);
    columns.Visit(Sample{}, [&](std::string_view name, double) { names.emplace(name); });
  }
  return names;
}

TEST(ColumnUnitTest, EveryColumnAWriterEmitsHasARule) {
  const std::set<std::string> names = EveryColumnName();
  // 38 fixed, 4 physics, 8 estimate columns and the signals of the controllers
  ASSERT_GT(names.size(), 38U + 4U + 8U + 10U);
  for (const std::string& name : names) {
    EXPECT_TRUE(ColumnUnit(name).has_value()) << "no unit rule for the column " << name;
  }
}

TEST(ColumnUnitTest, EachRuleGivesItsUnit) {
  const std::vector<std::pair<std::string_view, std::string_view>> expected{
      {"t_s", "s"},
      {"z_s_m", "m"},
      {"est_z_s_m", "m"},
      {"psi_rad", "rad"},
      {"bound_pitch_rad", "rad"},
      {"z_s_dot_m_per_s", "m/s"},
      {"s1_m_per_s", "m/s"},
      {"psi_dot_rad_per_s", "rad/s"},
      {"z_s_ddot_m_per_s2", "m/s^2"},
      {"d_hat1_m_per_s2", "m/s^2"},
      {"psi_ddot_rad_per_s2", "rad/s^2"},
      {"Fv_N", "N"},
      {"stop_f_N", "N"},
      {"Fpsi_cmd_Nm", "N m"},
      {"h1_per_s", "1/s"},
      {"zeta1_per_m", "1/m"},
      {"zeta2_per_rad", "1/rad"},
      // no unit in the name: flags, ratios, normalised errors
      {"rsd_f", "1"},
      {"rtf", "1"},
      {"airborne_r", "1"},
      {"clamped_heave", "1"},
      {"z1", "1"},
      {"theta_v_norm", "1"},
      {"fuzzy_v", "1"},
  };
  for (const auto& [name, unit] : expected) {
    const std::optional<std::string_view> got = ColumnUnit(name);
    ASSERT_TRUE(got.has_value()) << name;
    EXPECT_EQ(*got, unit) << name;
  }
}

// A name that ends with a unit the table does not know has no rule, rather than a wrong one.
TEST(ColumnUnitTest, AnUnknownUnitHasNoRule) {
  for (std::string_view name : {"mass_kg", "spring_N_per_m", "damper_Ns_per_m", "frequency_Hz",
                                "area_m2", "rate_per_s2", "cycle_kg_per_s"}) {
    EXPECT_FALSE(ColumnUnit(name).has_value()) << name << " -> " << ColumnUnit(name).value_or("");
  }
}

}  // namespace
}  // namespace suspsim
