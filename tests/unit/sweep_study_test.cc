// Tests of study files (sweep/study.h): what a good file gives, and the bad-input suite of
// tests/studies_bad (each file's first line: "# expect: MESSAGE", the exact error, with the
// file, the line and the key), rejected before any run.
#include "suspsim/sweep/study.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "suspsim/io/scenario_io.h"

namespace suspsim::sweep {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const fs::path kSourceDir = SUSPSIM_SOURCE_DIR;

std::string LoadError(std::string_view text) {
  try {
    (void)LoadStudyString(text, "s.toml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepStudy, ShippedStudiesLoad) {
  const Study study = LoadStudyFile(kSourceDir / "studies" / "paper-robustness.toml");
  EXPECT_EQ(study.name, "paper-robustness");
  EXPECT_EQ(study.draws, 1000);
  EXPECT_EQ(study.NumRuns(), 1000);
  EXPECT_EQ(study.cases.size(), 6u);  // the paper's six, named
  for (const StudyCase& c : study.cases) EXPECT_TRUE(c.fault);
  EXPECT_EQ(study.VariedKeys().size(), 8u);
  EXPECT_EQ(study.VariedKeys().front(), "plant.truth.sprung_mass_kg");

  const Study quick = LoadStudyFile(kSourceDir / "studies" / "quick.toml");
  EXPECT_EQ(quick.cases.size(), 6u);  // 3 controllers x fault on, off
  EXPECT_EQ(quick.GridSize(), 2);
  EXPECT_EQ(quick.NumRuns(), 8);
  EXPECT_DOUBLE_EQ(quick.base.simulation.duration_s, 2.0);  // [set]
  EXPECT_EQ(quick.base.metric_windows[0].name, "0-2s");

  // the deployment chain's study: its scenario file, relative to the study, is the chain
  const Study deployed = LoadStudyFile(kSourceDir / "studies" / "deployment-robustness.toml");
  EXPECT_EQ(deployed.NumRuns(), 1000);
  EXPECT_EQ(deployed.cases.size(), 4u);  // 4 controllers, fault on
  EXPECT_EQ(deployed.base.simulation.control_period_s, 1e-3);
  EXPECT_EQ(deployed.base.sensors.feedback, Feedback::kEstimated);
  EXPECT_GT(deployed.base.controller.afppf_ftc.actuator_bandwidth_Hz, 0.0);
  EXPECT_EQ(deployed.VariedKeys().size(), 20u);
}

TEST(SweepStudy, DefaultsAndRanges) {
  const Study s = LoadStudyString(R"(
name = "d"
scenario = "paper"
[[vary]]
key = "road.amplitude_m"
range = { start = 0.1, stop = 0.3, step = 0.05 }
)",
                                  "d.toml");
  // controllers = "all": every built-in law, not the plugin (it needs [controller.plugin])
  EXPECT_EQ(s.cases.size(), ControllerCatalogue().size() - 1);
  EXPECT_TRUE(s.cases.front().fault);  // the paper has a fault schedule
  EXPECT_EQ(s.draws, 1);
  EXPECT_EQ(s.seed, 0u);
  ASSERT_EQ(s.variables.size(), 1u);
  ASSERT_EQ(s.variables[0].values.size(), 5u);  // the stop is included
  EXPECT_DOUBLE_EQ(std::get<double>(s.variables[0].values.back()), 0.3);
  EXPECT_EQ(CaseName(s.cases.front()), "passive/fault-on");
}

TEST(SweepStudy, BaseScenarioFileIsRelativeToTheStudy) {
  const fs::path dir = fs::temp_directory_path() / "suspsim_sweep_study_test";
  fs::create_directories(dir / "sub");
  {
    std::ofstream(dir / "sub" / "base.toml") << "name = \"b\"\n[road]\ntype = \"flat\"\n"
                                                "[controller]\nkind = \"passive\"\n";
    std::ofstream(dir / "sub" / "study.toml") << "name = \"s\"\nscenario = \"base.toml\"\n";
  }
  const Study s = LoadStudyFile(dir / "sub" / "study.toml");
  EXPECT_EQ(s.base.name, "b");
  EXPECT_FALSE(s.cases.front().fault);  // no fault schedule: fault off by default
  fs::remove_all(dir);
}

TEST(SweepStudy, SetDrawsChecks) {
  const std::string grid_only = LoadError(
      "name = \"g\"\nscenario = \"paper\"\ndraws = 3\n[[vary]]\nkey = \"road.amplitude_m\"\n"
      "values = [0.1]\n");
  EXPECT_THAT(grid_only, StartsWith("s.toml:3: draws: 3 draws but no random variable"));
  Study grid = LoadStudyString(
      "name = \"g\"\nscenario = \"paper\"\n[[vary]]\nkey = \"road.amplitude_m\"\nvalues = [0.1]\n",
      "g.toml");
  EXPECT_THROW(SetDraws(grid, 2), std::invalid_argument);
  EXPECT_NO_THROW(SetDraws(grid, 1));
}

TEST(SweepStudy, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(LoadError("name = \"x\"\nscenario = \"paper\"\n[[vary]]\nkey = \"plant.truth.nosuch\"\n"
                      "uniform = { min = 1.0, max = 2.0 }\n")
                .substr(0, 34),
            "s.toml:4: plant.truth.nosuch: unkn");
  EXPECT_THAT(LoadError("name = \"x\"\nscenario = \"paper\"\nbogus = 1\n"),
              StartsWith("s.toml:3: bogus: unknown key; allowed: name, description"));
}

std::vector<fs::path> TomlFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".toml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Each file of tests/studies_bad is one broken study; its first line says the exact message.
TEST(SweepStudy, BadInputSuiteGivesTheExactMessages) {
  const fs::path dir = kSourceDir / "tests" / "studies_bad";
  const auto files = TomlFiles(dir);
  ASSERT_GE(files.size(), 8u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    std::ifstream in(file);
    std::string first;
    std::getline(in, first);
    constexpr std::string_view kTag = "# expect: ";
    ASSERT_THAT(first, StartsWith(kTag));
    const std::string expected = first.substr(kTag.size());
    ASSERT_THAT(expected, StartsWith(file.filename().string() + ":"));
    try {
      (void)LoadStudyFile(file);
      ADD_FAILURE() << "loaded without error";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.what(), (dir / expected).string());
      EXPECT_GT(e.line(), 0);
      EXPECT_FALSE(e.key().empty());
      EXPECT_THAT(expected, HasSubstr(fmt::format(":{}: {}: ", e.line(), e.key())));
    }
  }
}

}  // namespace
}  // namespace suspsim::sweep
