// A controller as a shared library (suspsim/plugin.h): the example skyhook plugin against the
// built-in law, bit for bit, and each way a plugin can fail, with its message.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "suspsim/control/controller_config.h"
#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/run_case.h"
#include "suspsim/io/scenario_overrides.h"
#include "suspsim/report/paper.h"

namespace suspsim {
namespace {

std::filesystem::path FaultyPlugin(int fault) {
  return std::filesystem::path(SUSPSIM_PLUGIN_DIR) /
         ("libfaulty_plugin_" + std::to_string(fault) + ".so");
}

Scenario WithPlugin(Scenario s, const std::filesystem::path& path,
                    std::vector<PluginParam> params = {}) {
  s.controller.kind = ControllerKind::kPlugin;
  s.controller.plugin.path = path;
  s.controller.plugin.params = std::move(params);
  return s;
}

Scenario ShortPaper(double control_period_s) {
  Scenario s = BuiltinScenario("paper");
  s.simulation.duration_s = 2.0;
  s.simulation.control_period_s = control_period_s;
  return s;
}

std::string LoadError(const Scenario& s) {
  try {
    RunCase(s);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

/// Same trajectory to the last bit: states, accelerations, commands and forces of every sample.
void ExpectSameTrajectory(const Trajectory& a, const Trajectory& b) {
  ASSERT_EQ(a.samples.size(), b.samples.size());
  ASSERT_GT(a.samples.size(), 100u);
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    const Sample& p = a.samples[k];
    const Sample& q = b.samples[k];
    ASSERT_EQ(p.t_s, q.t_s);
    for (int i = 0; i < kNumHalfCarStates; ++i) ASSERT_EQ(p.x[i], q.x[i]) << "sample " << k;
    ASSERT_EQ(p.zs_ddot_m_per_s2, q.zs_ddot_m_per_s2) << "sample " << k;
    ASSERT_EQ(p.pitch_ddot_rad_per_s2, q.pitch_ddot_rad_per_s2) << "sample " << k;
    ASSERT_EQ(p.commanded.heave_N, q.commanded.heave_N) << "sample " << k;
    ASSERT_EQ(p.commanded.pitch_Nm, q.commanded.pitch_Nm) << "sample " << k;
    ASSERT_EQ(p.wheels.front_N, q.wheels.front_N) << "sample " << k;
    ASSERT_EQ(p.wheels.rear_N, q.wheels.rear_N) << "sample " << k;
  }
}

class SkyhookPluginTest : public ::testing::TestWithParam<double> {};

TEST_P(SkyhookPluginTest, EqualsTheBuiltInLawToTheLastBit) {
  const double period_s = GetParam();
  // the hybrid law exercises all four coefficients
  Scenario builtin = ShortPaper(period_s);
  builtin.controller.kind = ControllerKind::kHybrid;
  builtin.controller.hybrid = {.front_Ns_per_m = 3000.0, .rear_Ns_per_m = 3500.0, .alpha = 0.7};
  const HookCoefficients k = CoefficientsOf(builtin.controller.hybrid);
  const Scenario plugin = WithPlugin(ShortPaper(period_s), SUSPSIM_SKYHOOK_PLUGIN,
                                     {{"sky_front_Ns_per_m", k.sky_front_Ns_per_m},
                                      {"sky_rear_Ns_per_m", k.sky_rear_Ns_per_m},
                                      {"ground_front_Ns_per_m", k.ground_front_Ns_per_m},
                                      {"ground_rear_Ns_per_m", k.ground_rear_Ns_per_m}});
  CaseOptions keep;
  keep.keep_trajectory = true;
  const CaseRun a = RunCase(builtin, keep);
  const CaseRun b = RunCase(plugin, keep);
  ASSERT_TRUE(a.status.ok()) << a.status.message;
  ASSERT_TRUE(b.status.ok()) << b.status.message;
  ExpectSameTrajectory(a.trajectory, b.trajectory);
  // and the law acts: the body is not where the passive car's would be
  Scenario passive = ShortPaper(period_s);
  passive.controller.kind = ControllerKind::kPassive;
  const CaseRun c = RunCase(passive, keep);
  EXPECT_GT(std::abs(c.trajectory.samples.back().x[kZsDot] - a.trajectory.samples.back().x[kZsDot]),
            1e-6);
}

TEST_P(SkyhookPluginTest, WithItsDefaultsEqualsTheBuiltInSkyhook) {
  Scenario builtin = ShortPaper(GetParam());
  builtin.controller.kind = ControllerKind::kSkyhook;  // 4000 N s/m per axle, as the plugin
  CaseOptions keep;
  keep.keep_trajectory = true;
  const CaseRun a = RunCase(builtin, keep);
  const CaseRun b = RunCase(WithPlugin(ShortPaper(GetParam()), SUSPSIM_SKYHOOK_PLUGIN), keep);
  ASSERT_TRUE(a.status.ok() && b.status.ok()) << a.status.message << b.status.message;
  ExpectSameTrajectory(a.trajectory, b.trajectory);
}

// continuous-time control (the law at every stage) and 1 kHz sampled-data control
INSTANTIATE_TEST_SUITE_P(Chains, SkyhookPluginTest, ::testing::Values(0.0, 1e-3));

TEST(Plugin, MissingLibrary) {
  const std::string e = LoadError(WithPlugin(ShortPaper(1e-3), "/nonexistent/libnone.so"));
  EXPECT_NE(e.find("controller.plugin.path: plugin '/nonexistent/libnone.so': no such file"),
            std::string::npos)
      << e;
}

TEST(Plugin, AbiVersionMismatch) {
  const std::string e = LoadError(WithPlugin(ShortPaper(1e-3), FaultyPlugin(1)));
  EXPECT_NE(e.find("was built for plugin ABI version 99; this suspsim loads version 1"),
            std::string::npos)
      << e;
}

TEST(Plugin, MissingSymbol) {
  const std::string e = LoadError(WithPlugin(ShortPaper(1e-3), FaultyPlugin(2)));
  EXPECT_NE(e.find("has no symbol suspsim_plugin_reset"), std::string::npos) << e;
  EXPECT_NE(e.find("libfaulty_plugin_2.so"), std::string::npos) << e;
}

TEST(Plugin, CreateRefusesItsParameters) {
  const std::string e = LoadError(WithPlugin(ShortPaper(1e-3), FaultyPlugin(3), {{"gain", 1.0}}));
  EXPECT_NE(e.find("refused its parameters: gain_Ns_per_m missing (given 1 parameters, the "
                   "first gain)"),
            std::string::npos)
      << e;
}

TEST(Plugin, ExampleRefusesAnUnknownParameter) {
  const std::string e =
      LoadError(WithPlugin(ShortPaper(1e-3), SUSPSIM_SKYHOOK_PLUGIN, {{"sky_Ns_per_m", 1.0}}));
  EXPECT_NE(e.find("unknown parameter 'sky_Ns_per_m'"), std::string::npos) << e;
}

TEST(Plugin, NonFiniteParameterIsAValidationError) {
  const std::string e = LoadError(
      WithPlugin(ShortPaper(1e-3), SUSPSIM_SKYHOOK_PLUGIN, {{"sky_front_Ns_per_m", NAN}}));
  EXPECT_NE(e.find("controller.plugin.params.sky_front_Ns_per_m = nan: must be finite"),
            std::string::npos)
      << e;
}

/// A step error or a NaN force stops the run at the first control instant from 0.5 s with
/// controller_error, naming the plugin, the time and the cause.
void ExpectStopsAtHalfASecond(int fault, const std::string& cause) {
  const CaseRun run = RunCase(WithPlugin(ShortPaper(1e-3), FaultyPlugin(fault)));
  EXPECT_EQ(run.status.reason, Termination::kControllerError);
  EXPECT_NEAR(run.status.t_s, 0.5, 1e-12);
  const std::string& m = run.status.message;
  EXPECT_NE(m.find("plugin '"), std::string::npos) << m;
  EXPECT_NE(m.find("libfaulty_plugin_" + std::to_string(fault) + ".so' failed at t = 0.5 s: "),
            std::string::npos)
      << m;
  EXPECT_NE(m.find(cause), std::string::npos) << m;
  EXPECT_EQ(TerminationName(run.report.status.reason), "controller_error");
}

TEST(Plugin, StepErrorStopsTheRun) {
  // the 501st instant: t = 0, 1 ms, ..., 0.5 s
  ExpectStopsAtHalfASecond(4, "its step returned 7: the law diverged (step 501)");
}

TEST(Plugin, NonFiniteForceStopsTheRun) {
  ExpectStopsAtHalfASecond(5, "returned a non-finite force (front -501 N, rear nan N)");
}

TEST(Plugin, SampledDataCallsItOncePerControlInstantOnAFreshInstance) {
  // the counting plugin commands -n N at its n-th call: the first run and a second one (a new
  // instance, from 1 again) log the same front force at each instant
  Scenario s = WithPlugin(ShortPaper(1e-3), FaultyPlugin(6));
  s.simulation.log_period_s = 0.1;
  CaseOptions keep;
  keep.keep_trajectory = true;
  for (int run = 0; run < 2; ++run) {
    const CaseRun r = RunCase(s, keep);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    ASSERT_EQ(r.trajectory.samples.size(), 21u);
    for (const Sample& smp : r.trajectory.samples) {
      // the sample at t logs the command of the instant t: call number t / 1 ms + 1; the run
      // ends at 2 s without an instant there (the last command is the one of 1.999 s)
      const double calls = std::min(std::round(smp.t_s / 1e-3) + 1.0, 2000.0);
      EXPECT_EQ(smp.signals[0], -calls) << "t = " << smp.t_s;
    }
  }
}

}  // namespace
}  // namespace suspsim

namespace suspsim {
namespace {

TEST(Plugin, JoinsThePaperAsASeventhContender) {
  // the paper's scenario with the example plugin as its controller, shortened
  Scenario s = WithPlugin(BuiltinScenario("paper"), SUSPSIM_SKYHOOK_PLUGIN);
  s.simulation.duration_s = 1.0;
  const std::vector<PaperCase> cases = RunPaperCases(s, {});
  ASSERT_EQ(cases.size(), 14u);  // the paper's six and the plugin, fault off and on
  int plugins = 0;
  for (const PaperCase& c : cases) {
    if (c.controller != ControllerKind::kPlugin) continue;
    ++plugins;
    EXPECT_TRUE(c.result.status.ok()) << c.result.status.message;
    EXPECT_EQ(c.report.controller, "plugin");
  }
  EXPECT_EQ(plugins, 2);
  // without a plugin in the scenario, the paper's six alone
  Scenario paper = BuiltinScenario("paper");
  paper.simulation.duration_s = 0.2;
  EXPECT_EQ(RunPaperCases(paper, {}).size(), 12u);
}

}  // namespace
}  // namespace suspsim

namespace suspsim {
namespace {

TEST(Plugin, ParamOverridesAddOrReplaceAndRejectNonNumbers) {
  PluginConfig p;
  ApplyPluginParam(p, "gain_Ns_per_m=4000");
  ApplyPluginParam(p, "alpha=0.5");
  ApplyPluginParam(p, "gain_Ns_per_m=3000");
  ASSERT_EQ(p.params.size(), 2u);
  EXPECT_EQ(p.params[0], (PluginParam{"gain_Ns_per_m", 3000.0}));
  EXPECT_EQ(p.params[1], (PluginParam{"alpha", 0.5}));
  try {
    ApplyPluginParam(p, "alpha=soft");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--plugin-param 'alpha=soft': 'soft' is not a finite number");
  }
  EXPECT_THROW(ApplyPluginParam(p, "=1"), std::invalid_argument);
}

}  // namespace
}  // namespace suspsim
