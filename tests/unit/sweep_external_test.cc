// An outside law as one more contender of a study (AddExternalContender): its cases, names,
// checks, and the engine giving each case a fresh instance.

#include <atomic>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "suspsim/control/controllers/external_controller.h"
#include "suspsim/sweep/engine.h"
#include "suspsim/sweep/runs_csv.h"
#include "suspsim/sweep/study.h"

namespace suspsim::sweep {
namespace {

using ::testing::HasSubstr;

constexpr const char* kStudy = R"(
name = "outside"
scenario = "paper"
controllers = ["passive", "skyhook"]
faults = ["on", "off"]
draws = 2
seed = 3
[set]
"simulation.duration_s" = 0.5
"simulation.control_period_s" = 0.001
"faults.heave[0].start_s" = 0.1
"faults.heave[0].end_s" = 0.4
"faults.pitch[0].start_s" = 0.1
"faults.pitch[0].end_s" = 0.4
"metrics.windows[0].name" = "all"
"metrics.windows[0].end_s" = 0.5
[[vary]]
key = "plant.truth.sprung_mass_kg"
apply = "add"
uniform = { min = -100.0, max = 100.0 }
)";

/// No force at all: the passive car, with a count of the instances made and stepped.
class ZeroForce final : public ExternalLaw {
 public:
  explicit ZeroForce(std::atomic<int>* steps_of_a_reused_instance)
      : reused_(steps_of_a_reused_instance) {}
  bool Step(double t_s, const HalfCarState&, const RoadInput&, WheelForces& forces,
            std::string&) noexcept override {
    if (t_s < last_t_s_) reused_->fetch_add(1);  // a second simulation on this instance
    last_t_s_ = t_s;
    forces = WheelForces{};
    return true;
  }
  void Reset() override { last_t_s_ = -1.0; }
  std::string Name() const override { return "zero force"; }

 private:
  std::atomic<int>* reused_;
  double last_t_s_{-1.0};
};

TEST(SweepExternal, JoinsWithOneCasePerFaultSettingAfterTheStudysCases) {
  Study study = LoadStudyString(kStudy, "outside.toml");
  ASSERT_EQ(study.cases.size(), 4u);
  std::atomic<int> reused{0};
  AddExternalContender(study, {"zero", [&] { return std::make_shared<ZeroForce>(&reused); }});
  ASSERT_EQ(study.cases.size(), 6u);
  EXPECT_EQ(CaseName(study.cases[4]), "zero/fault-on");
  EXPECT_EQ(CaseName(study.cases[5]), "zero/fault-off");
  EXPECT_EQ(CaseControllerName(study.cases[0]), "passive");
  EXPECT_EQ(CaseControllerName(study.cases[4]), "zero");
}

TEST(SweepExternal, BadContendersAreRefused) {
  Study study = LoadStudyString(kStudy, "outside.toml");
  std::atomic<int> reused{0};
  const auto make = [&] { return std::make_shared<ZeroForce>(&reused); };
  EXPECT_THAT(
      [&] {
        AddExternalContender(study, {"", make});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("needs a name")));
  EXPECT_THAT(
      [&] {
        AddExternalContender(study, {"skyhook", make});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("built-in controller")));
  EXPECT_THAT(
      [&] {
        AddExternalContender(study, {"nothing", nullptr});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("no factory")));
  AddExternalContender(study, {"zero", make});
  EXPECT_THAT(
      [&] {
        AddExternalContender(study, {"zero", make});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("added twice")));
  EXPECT_EQ(study.cases.size(), 6u);  // the refused ones added nothing
}

TEST(SweepExternal, AZeroForceLawEqualsThePassiveCarInEveryRunWithAFreshInstancePerCase) {
  Study study = LoadStudyString(kStudy, "outside.toml");
  std::atomic<int> made{0};
  std::atomic<int> reused{0};
  AddExternalContender(study, {"zero", [&] {
                                 made.fetch_add(1);
                                 return std::make_shared<ZeroForce>(&reused);
                               }});
  const std::vector<long> runs{0, 1};
  std::vector<RunResult> results;
  const long reported = RunSweep(study, runs, 2, [&](RunResult&& r) {
    results.push_back(std::move(r));
    return true;
  });
  ASSERT_EQ(reported, 2);
  EXPECT_EQ(made.load(), 2 * 2);  // 2 runs x (fault on, off)
  EXPECT_EQ(reused.load(), 0);
  std::string csv = RunsCsvHeader(study);
  for (const RunResult& r : results) {
    ASSERT_EQ(r.cases.size(), 6u);
    for (std::size_t k : {4u, 5u}) ASSERT_EQ(r.cases[k].status, "reached_end") << r.cases[k].cause;
    const WindowMetrics& passive_off = r.cases[1].report.windows.at(0);
    const WindowMetrics& zero_off = r.cases[5].report.windows.at(0);
    const WindowMetrics& zero_on = r.cases[4].report.windows.at(0);
    EXPECT_EQ(r.cases[5].report.controller, "zero");
    // fault off: no force on the passive car's plant, the same arithmetic to the last bit
    EXPECT_EQ(zero_off.rms_zs_ddot_m_per_s2, passive_off.rms_zs_ddot_m_per_s2);
    EXPECT_EQ(zero_off.rms_pitch_rad, passive_off.rms_pitch_rad);
    EXPECT_GT(zero_off.rms_zs_ddot_m_per_s2, 0.0);
    // fault on: the fault's bias (300 N heave, 100 N m pitch) acts on the outside law's
    // actuators as on any actuated law's, so the zero command is no longer the passive car
    EXPECT_GT(zero_on.rms_heave_force_N, 50.0);
    EXPECT_EQ(zero_off.rms_heave_force_N, 0.0);
    csv += RunsCsvRows(study, r);
  }
  EXPECT_THAT(csv, HasSubstr(",zero,on,reached_end,"));
  EXPECT_THAT(csv, HasSubstr(",zero,off,reached_end,"));
}

TEST(SweepExternal, AFactoryThatThrowsMakesItsCasesInvalidWithTheCause) {
  Study study = LoadStudyString(kStudy, "outside.toml");
  AddExternalContender(study, {"broken", []() -> std::shared_ptr<ExternalLaw> {
                                 throw std::runtime_error("no instance today");
                               }});
  const RunResult r = ExecuteRun(study, 0);
  ASSERT_EQ(r.cases.size(), 6u);
  EXPECT_EQ(r.cases[4].status, kStatusInvalid);
  EXPECT_THAT(r.cases[4].cause, HasSubstr("no instance today"));
  EXPECT_EQ(r.cases[1].status, "reached_end");
}

}  // namespace
}  // namespace suspsim::sweep
