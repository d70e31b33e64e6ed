#include "suspsim/report/figures.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "suspsim/io/output.h"
#include "suspsim/simulation/trajectory.h"
#include "suspsim/vehicle/half_car.h"

namespace suspsim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const char* const kFigures[] = {"fig03", "fig04", "fig05", "fig06", "fig07",
                                "fig08", "fig09", "fig10", "fig11"};

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A fresh folder OUT with OUT/runs, removed afterwards.
class FiguresTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    out_ = fs::temp_directory_path() /
           fmt::format("suspsim_figures_test_{}_{}", ::getpid(), info->name());
    fs::remove_all(out_);
    fs::create_directories(out_ / "runs");
  }
  void TearDown() override { fs::remove_all(out_); }

  // A short synthetic run, 0-15 s every 50 ms: the trajectory in memory and its CSV as
  // `suspsim paper` writes it (TrajectoryCsv); an adaptive controller has the two weight-norm
  // signals. `scale` multiplies the responses, so that a controller can stand out in the zoom.
  FigureRun MakeRun(const std::string& controller, bool fault, bool adaptive, double scale = 1.0) {
    Trajectory& trajectory = trajectories_.emplace_back();
    if (adaptive) trajectory.signal_names = {"z1", "z2", "theta_v_norm", "theta_psi_norm"};
    for (int k = 0; k <= 300; ++k) {
      Sample s;
      s.t_s = 0.05 * k;
      const double gain = (fault && s.t_s >= 5.0 && s.t_s < 10.0 ? 3.0 : 1.0) * scale;
      auto wave = [&](int c) {
        return gain * 0.01 * c * std::sin(2.0 * std::numbers::pi * 2.0 * s.t_s + c);
      };
      s.x[kZs] = wave(1);
      s.x[kPitch] = wave(2);
      s.zs_ddot_m_per_s2 = wave(3);
      s.pitch_ddot_rad_per_s2 = wave(4);
      s.out.rsd_front = wave(5);
      s.out.rsd_rear = wave(6);
      s.out.rtf_sum = wave(7);
      s.out.rtf_front = wave(8);
      s.out.rtf_rear = wave(9);
      s.applied.heave_N = wave(10);
      s.applied.pitch_Nm = wave(11);
      if (adaptive) {
        s.signals[0] = wave(12);
        s.signals[1] = wave(13);
        s.signals[2] = gain * (1.0 - std::exp(-s.t_s));
        s.signals[3] = 0.5 * s.signals[2];
      }
      trajectory.samples.push_back(s);
    }
    FigureRun run;
    run.controller = controller;
    run.fault = fault;
    run.csv = out_ / "runs" / fmt::format("{}_fault-{}.csv", controller, fault ? "on" : "off");
    run.trajectory = &trajectory;
    std::ofstream(run.csv, std::ios::binary)
        << TrajectoryCsv(trajectory, run.heave_envelope, run.pitch_envelope);
    return run;
  }

  std::deque<Trajectory> trajectories_;  // stable addresses for FigureRun::trajectory
  fs::path out_;
};

TEST_F(FiguresTest, WritesEveryFigureAsPngAndSvg) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "no gnuplot with the pngcairo and svg terminals";
  const std::vector<FigureRun> runs = {MakeRun("afppf", false, true), MakeRun("afppf", true, true)};
  const std::vector<fs::path> images = WritePaperFigures(out_, runs, FigureOptions{});

  ASSERT_EQ(images.size(), 2 * std::size(kFigures));
  for (const char* figure : kFigures) {
    for (const char* extension : {".png", ".svg"}) {
      const fs::path image = out_ / "figures" / (std::string(figure) + extension);
      EXPECT_NE(std::find(images.begin(), images.end(), image), images.end()) << image;
      ASSERT_TRUE(fs::exists(image)) << image;
      EXPECT_GT(fs::file_size(image), 1000u) << image;
    }
    EXPECT_TRUE(fs::exists(out_ / "figures" / (std::string(figure) + ".gp"))) << figure;
    EXPECT_EQ(ReadText(out_ / "figures" / (std::string(figure) + ".png")).substr(1, 3), "PNG");
    EXPECT_THAT(ReadText(out_ / "figures" / (std::string(figure) + ".svg")), HasSubstr("<svg"));
  }
  for (const auto& entry : fs::directory_iterator(out_ / "figures")) {
    EXPECT_NE(entry.path().extension(), ".part") << entry.path();
  }
}

TEST_F(FiguresTest, MissingCaseGivesEmptyPanelsAndNoAdaptiveFigureWithoutWeights) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "no gnuplot with the pngcairo and svg terminals";
  // Only a fault-free passive run: the fault panels are empty, figure 11 has nothing to draw.
  const std::vector<FigureRun> runs = {MakeRun("passive", false, false)};
  FigureOptions options;
  options.svg = false;
  const std::vector<fs::path> images = WritePaperFigures(out_, runs, options);
  EXPECT_EQ(images.size(), std::size(kFigures) - 1);
  EXPECT_TRUE(fs::exists(out_ / "figures" / "fig10.png"));
  EXPECT_FALSE(fs::exists(out_ / "figures" / "fig11.gp"));
  EXPECT_FALSE(fs::exists(out_ / "figures" / "fig10.svg"));
}

TEST_F(FiguresTest, ScriptsReadTheCsvsByNameRelativeToTheFiguresFolder) {
  const std::vector<FigureRun> runs = {MakeRun("passive", false, false),
                                       MakeRun("afppf", true, true)};
  FigureOptions options;
  options.png = options.svg = false;  // scripts only: no gnuplot needed
  EXPECT_TRUE(WritePaperFigures(out_, runs, options).empty());
  const std::string script = ReadText(out_ / "figures" / "fig03.gp");
  EXPECT_THAT(script, HasSubstr("'../runs/afppf_fault-on.csv' using \"t_s\":\"z_s_m\""));
  EXPECT_THAT(script, HasSubstr("\"bound_heave_m\""));
  EXPECT_THAT(script, HasSubstr("set datafile separator comma"));
  EXPECT_THAT(script, HasSubstr("set object 1 rect from 5, graph 0 to 10, graph 1"));
  EXPECT_THAT(ReadText(out_ / "figures" / "fig11.gp"), HasSubstr("\"theta_psi_norm\""));
}

TEST_F(FiguresTest, GnuplotFailureNamesTheFigureAndGivesItsStderr) {
  // A stand-in gnuplot that fails: no images may be left behind, the error carries its stderr.
  const fs::path bin = out_ / "bin";
  fs::create_directories(bin);
  {
    std::ofstream fake(bin / "gnuplot");
    fake << "#!/bin/sh\necho \"boom in $3\" >&2\nexit 3\n";
  }
  fs::permissions(bin / "gnuplot", fs::perms::owner_all);
  const char* old_path = std::getenv("PATH");
  const std::string saved = old_path == nullptr ? "" : old_path;
  ::setenv("PATH", (bin.string() + ":" + saved).c_str(), 1);
  const std::vector<FigureRun> runs = {MakeRun("afppf", true, true)};
  std::string message;
  try {
    WritePaperFigures(out_, runs, FigureOptions{});
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_THAT(message, HasSubstr("figures: fig0"));
  EXPECT_THAT(message, HasSubstr("exit status 3"));
  EXPECT_THAT(message, HasSubstr("boom in " + (out_ / "figures").string()));
  for (const auto& entry : fs::directory_iterator(out_ / "figures")) {
    EXPECT_NE(entry.path().extension(), ".png") << entry.path();
    EXPECT_NE(entry.path().extension(), ".svg") << entry.path();
    EXPECT_NE(entry.path().extension(), ".part") << entry.path();
  }
}

TEST_F(FiguresTest, ZoomRowsLeaveOutControllersFarAboveThePassiveOne) {
  // Steady-state RMS relative to the passive run: 0.5 (left out, > 0.3) and 0.1 (drawn).
  const std::vector<FigureRun> runs = {MakeRun("passive", false, false),
                                       MakeRun("backstepping", false, false, 0.5),
                                       MakeRun("afppf", false, true, 0.1)};
  FigureOptions options;
  options.png = options.svg = false;
  WritePaperFigures(out_, runs, options);
  const std::string script = ReadText(out_ / "figures" / "fig03.gp");
  EXPECT_THAT(script, HasSubstr("(a) Fault-free, zoom 2–15 s; not drawn: passive, backstepping"));
  EXPECT_THAT(script, HasSubstr("$run2 using 1:($1 >= 2 ? $2 : NaN) with lines ls 3"));
  EXPECT_THAT(script, Not(HasSubstr("$run1 using 1:($1 >= 2")));
}

TEST_F(FiguresTest, RangesComeFromTheTrajectoryInMemory) {
  // The CSV is for the scripts only: a header without rows does not change them.
  const FigureRun run = MakeRun("passive", false, false);
  std::ofstream(run.csv, std::ios::binary | std::ios::trunc) << "t_s,z_s_m\n";
  FigureOptions options;
  options.png = options.svg = false;
  WritePaperFigures(out_, {run}, options);
  const std::string script = ReadText(out_ / "figures" / "fig03.gp");
  EXPECT_THAT(script, HasSubstr("set xrange [0:15]"));
  EXPECT_THAT(script, HasSubstr("set xrange [2:15]"));
  EXPECT_THAT(script, HasSubstr(":\"z_s_m\":\"bound_heave_m\" every 1 with table"));
}

TEST_F(FiguresTest, MissingCsvNamesTheFile) {
  const FigureRun missing = MakeRun("backstepping", true, false);
  fs::remove(missing.csv);
  const std::vector<FigureRun> runs = {MakeRun("afppf", false, true), missing};
  try {
    WritePaperFigures(out_, runs, FigureOptions{});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(missing.csv.string()));
  }
}

TEST_F(FiguresTest, RunWithoutTrajectoryOrSamplesIsRefused) {
  FigureRun run = MakeRun("back-ppf", false, false);
  run.trajectory = nullptr;
  EXPECT_THROW(WritePaperFigures(out_, {run}, FigureOptions{}), std::invalid_argument);
  const Trajectory empty;
  run.trajectory = &empty;
  try {
    WritePaperFigures(out_, {run}, FigureOptions{});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(run.csv.string()));
    EXPECT_THAT(e.what(), HasSubstr("no samples"));
  }
}

}  // namespace
}  // namespace suspsim
