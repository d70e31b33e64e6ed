// trajectories.h5 of a sweep (sweep/sweep_trajectories.h), read back through the libhdf5 C
// API: a group per run and case with the runs.csv identity in its attributes, and each case's
// datasets the trajectory of that case simulated on its own.

#include "suspsim/sweep/sweep_trajectories.h"

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "support/hdf5_reader.h"
#include "suspsim/sweep/engine.h"
#include "suspsim/sweep/study.h"

namespace suspsim::sweep {
namespace {

namespace fs = std::filesystem;
using suspsim::testing::Hdf5Reader;

constexpr const char* kStudy = R"(
name = "kept"
scenario = "paper"
controllers = ["passive", "back-ppf"]
faults = ["on", "off"]
draws = 3
seed = 11
[set]
"simulation.duration_s" = 0.3
"faults.heave[0].start_s" = 0.1
"faults.heave[0].end_s" = 0.2
"faults.pitch[0].start_s" = 0.1
"faults.pitch[0].end_s" = 0.2
"metrics.windows[0].end_s" = 0.3
"metrics.windows[1].start_s" = 0.0
"metrics.windows[1].end_s" = 0.3
"metrics.windows[2].start_s" = 0.0
"metrics.windows[2].end_s" = 0.1
"metrics.windows[3].start_s" = 0.1
"metrics.windows[3].end_s" = 0.3
[[vary]]
key = "road.amplitude_m"
values = [0.05, 0.1]
[[vary]]
key = "plant.truth.sprung_mass_kg"
uniform = { min = 1200.0, max = 1600.0 }
)";

TEST(SweepTrajectoriesTest, GroupNamesFollowTheRunAndTheCase) {
  EXPECT_EQ(RunGroupName(42), "run_000042");
  EXPECT_EQ(RunGroupName(1234567), "run_1234567");
  EXPECT_EQ(CaseGroupName({ControllerKind::kBacksteppingPpf, true, {}}), "back-ppf_fault-on");
  EXPECT_EQ(CaseGroupName({ControllerKind::kAfppfFtc, false, {}}), "afppf-ftc_fault-off");
}

TEST(SweepTrajectoriesTest, EveryRunAndCaseIsAGroupWithItsTrajectory) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("suspsim_sweep_trajectories_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Study study = LoadStudyString(kStudy, "kept.toml");
  ASSERT_EQ(study.NumRuns(), 6);
  std::vector<long> runs;
  for (long i = 0; i < study.NumRuns(); ++i) runs.push_back(i);
  {
    SweepTrajectories trajectories(dir, study);
    const long done = RunSweep(
        study, runs, 2,
        [&](RunResult&& r) {
          trajectories.Append(r);
          return true;
        },
        Trajectories::kKeep);
    ASSERT_EQ(done, 6);
    EXPECT_FALSE(fs::exists(dir / "trajectories.h5")) << "in place before Commit";
    trajectories.Commit();
  }
  const Hdf5Reader h5(dir / "trajectories.h5");
  EXPECT_EQ(h5.TextAttribute("/", "study"), "kept");
  EXPECT_EQ(h5.TextAttribute("/", "scenario"), "paper");
  const std::vector<std::string> run_groups = h5.Members("/");
  ASSERT_EQ(run_groups.size(), 6U);
  std::size_t case_groups = 0;
  for (long i = 0; i < 6; ++i) {
    const std::string run = fmt::format("/{}", RunGroupName(i));
    EXPECT_EQ(run_groups[static_cast<std::size_t>(i)], RunGroupName(i)) << "not in index order";
    EXPECT_EQ(h5.IntegerAttribute(run, "run"), i);
    EXPECT_EQ(h5.IntegerAttribute(run, "draw"), i / 2);  // two grid points per draw
    const RunPoint point = DrawRun(study, i);
    EXPECT_EQ(h5.NumberAttribute(run, "road.amplitude_m"),
              std::get<double>(point.values[0].second));
    EXPECT_EQ(h5.NumberAttribute(run, "plant.truth.sprung_mass_kg"),
              std::get<double>(point.values[1].second));
    const std::vector<std::string> cases = h5.Members(run);
    ASSERT_EQ(cases.size(), study.cases.size());
    for (std::size_t c = 0; c < cases.size(); ++c) {
      EXPECT_EQ(cases[c], CaseGroupName(study.cases[c])) << "not in the study's case order";
    }
    case_groups += cases.size();
  }
  EXPECT_EQ(case_groups, 6U * 4U);

  // run 3, back-ppf with the fault: the datasets are that case simulated alone, exactly
  const StudyCase back_ppf{ControllerKind::kBacksteppingPpf, true, {}};
  const std::string group = fmt::format("/{}/{}", RunGroupName(3), CaseGroupName(back_ppf));
  EXPECT_EQ(h5.TextAttribute(group, "controller"), "back-ppf");
  EXPECT_EQ(h5.TextAttribute(group, "fault"), "on");
  EXPECT_EQ(h5.TextAttribute(group, "status"), "reached_end");
  EXPECT_EQ(h5.NumberAttribute(group, "t_end_s"), 0.3);
  const SimulationResult alone = SimulateCase(study, 3, back_ppf);
  const std::vector<double> t = h5.Doubles(group + "/t_s");
  const std::vector<double> z = h5.Doubles(group + "/z_s_m");
  const std::vector<double> force = h5.Doubles(group + "/Fv_N");
  ASSERT_EQ(t.size(), alone.trajectory.samples.size());
  ASSERT_EQ(t.size(), 301U);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Sample& s = alone.trajectory.samples[i];
    ASSERT_EQ(t[i], s.t_s) << i;
    ASSERT_EQ(z[i], s.x[0]) << i;
    ASSERT_EQ(force[i], s.applied.heave_N) << i;
  }
  EXPECT_EQ(h5.TextAttribute(group + "/Fv_N", "units"), "N");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace suspsim::sweep
