// Replays every input the fuzzers (fuzz/) are seeded with and every input kept in
// tests/fuzz_regressions/{scenario,road,study}/ (inputs that once crashed or hung a target, and
// hand-written adversarial ones): each must load or be rejected with the documented exception,
// under the same checks as the fuzz drivers (a loaded scenario saves and reloads to itself; a
// loaded study draws and builds its first and last runs). Run in the ASan + UBSan build too, so
// a memory error on one of them fails there. Every folder must exist and hold inputs: a loop over
// nothing would pass silently.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "suspsim/io/scenario_io.h"
#include "suspsim/road/road.h"
#include "suspsim/sweep/draws.h"
#include "suspsim/sweep/study.h"

namespace suspsim {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = SUSPSIM_SOURCE_DIR;

/// The regular files of `dir` with the extension `ext` (README.md excluded), sorted. Fails the
/// test if the folder is missing.
std::vector<fs::path> FilesIn(const fs::path& dir, const std::string& ext) {
  std::vector<fs::path> files;
  EXPECT_TRUE(fs::is_directory(dir)) << dir << " is missing";
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ext) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  EXPECT_FALSE(files.empty()) << "no *" << ext << " input in " << dir;
  return files;
}

/// The kept regression inputs of one target plus its seed folders.
std::vector<fs::path> Inputs(const std::string& kind, const std::string& ext,
                             const std::vector<fs::path>& seed_dirs) {
  std::vector<fs::path> files = FilesIn(kSourceDir / "tests" / "fuzz_regressions" / kind, ext);
  for (const fs::path& dir : seed_dirs) {
    const std::vector<fs::path> seeds = FilesIn(kSourceDir / dir, ext);
    files.insert(files.end(), seeds.begin(), seeds.end());
  }
  return files;
}

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// What fuzz/fuzz_scenario.cc checks; the source name puts relative paths in scenarios/.
void CheckScenarioInput(const std::string& text) {
  const std::string source = std::string(SUSPSIM_SOURCE_DIR) + "/scenarios/fuzz-input.toml";
  Scenario scenario;
  try {
    scenario = LoadScenarioString(text, source);
  } catch (const ScenarioError&) {
    return;
  }
  const std::string saved = SaveScenarioToString(scenario);
  EXPECT_EQ(LoadScenarioString(saved, source), scenario) << saved;
}

// What fuzz/fuzz_road.cc checks.
void CheckRoadInput(const std::string& text) {
  SampledRoad road;
  try {
    road = ParseMeasuredRoad(text, "fuzz-input.csv", 20.0, 2.7, 0.05);
  } catch (const std::runtime_error&) {
    return;
  } catch (const std::invalid_argument&) {
    return;
  }
  const RoadProfile profile = road;
  for (double t_s = -1.0; t_s < 10.0; t_s += 0.25) (void)EvaluateRoad(profile, t_s);
}

// What fuzz/fuzz_study.cc checks.
void CheckStudyInput(const std::string& text) {
  const std::string source = std::string(SUSPSIM_SOURCE_DIR) + "/studies/fuzz-input.toml";
  sweep::Study study;
  try {
    study = sweep::LoadStudyString(text, source);
  } catch (const ScenarioError&) {
    return;
  }
  const long runs = study.NumRuns();
  ASSERT_GE(runs, 1);
  for (const long run : {0L, runs - 1}) {
    const sweep::RunPoint point = sweep::DrawRun(study, run);
    try {
      (void)sweep::BuildRunScenario(study, point);
    } catch (const ScenarioError&) {
      // a combination of values the scenario rejects: an invalid run, as the sweep reports it
    } catch (const std::invalid_argument&) {
      // the same, from a value's own check
    }
  }
}

TEST(FuzzRegressionTest, ScenarioInputsLoadOrAreRejected) {
  const auto files = Inputs("scenario", ".toml", {"scenarios", "tests/scenarios_bad"});
  EXPECT_GE(files.size(), 50U);  // 5 shipped, 50 bad, the kept regressions
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    EXPECT_NO_THROW(CheckScenarioInput(Read(file)));
  }
}

TEST(FuzzRegressionTest, RoadInputsLoadOrAreRejected) {
  const auto files = Inputs("road", ".csv", {"scenarios/roads"});
  EXPECT_GE(files.size(), 2U);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    EXPECT_NO_THROW(CheckRoadInput(Read(file)));
  }
}

TEST(FuzzRegressionTest, StudyInputsLoadOrAreRejected) {
  const auto files = Inputs("study", ".toml", {"studies", "tests/studies_bad"});
  EXPECT_GE(files.size(), 20U);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    EXPECT_NO_THROW(CheckStudyInput(Read(file)));
  }
}

// fuzz_road, second 60 s run: 3 non-uniform rows spanning 1310 km asked for 2.6e7 resampled points
// (630 MB, over 30 s under ASan on a loaded machine). Now refused above 1e7 points, at once.
TEST(FuzzRegressionTest, HugeResampledMeasuredRoadIsRefused) {
  const std::string text = Read(fs::path(SUSPSIM_SOURCE_DIR) / "tests" / "fuzz_regressions" /
                                "road" / "timeout-resample-1310km.csv");
  try {
    (void)ParseMeasuredRoad(text, "fuzz.csv", 20.0, 2.7, 0.05);
    ADD_FAILURE() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "fuzz.csv:3: distances span 1310223.25 m, more than 1e7 resampled "
                 "points at spacing_m = 0.05 m");
  }
  // Just above the ceiling is refused too, before anything is allocated (loading exactly 1e7
  // points works but takes 1.3 s, too slow for a unit test).
  EXPECT_THROW((void)ParseMeasuredRoad("0,0\n1,0\n500001,0\n", "big.csv", 20.0, 2.7, 0.05),
               std::runtime_error);
}

// ParseMeasuredRoad is LoadMeasuredRoad on text: same road, same messages with the given name.
TEST(FuzzRegressionTest, ParseMeasuredRoadMatchesTheFileReader) {
  const fs::path file =
      fs::path(SUSPSIM_SOURCE_DIR) / "scenarios" / "roads" / "example_measured_road.csv";
  EXPECT_EQ(ParseMeasuredRoad(Read(file), file.string(), 20.0, 2.7),
            LoadMeasuredRoad(file, 20.0, 2.7));
  try {
    (void)ParseMeasuredRoad("distance_m,height_m\n0,0\n", "text.csv", 20.0, 2.7);
    ADD_FAILURE() << "one row accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "text.csv:2: only 1 data row; at least 2 rows distance_m,height_m are required");
  }
}

}  // namespace
}  // namespace suspsim
