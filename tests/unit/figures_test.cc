#include "suspsim/figures.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "suspsim/output.h"

namespace suspsim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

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

  // A short synthetic run with the real CSV header (TrajectoryColumns) and, for an adaptive
  // controller, the two weight-norm signals; 0-15 s every 50 ms.
  fs::path WriteCsv(const std::string& controller, bool fault, bool adaptive,
                    const std::vector<std::string>& drop = {}) {
    std::vector<std::string> columns = TrajectoryColumns();
    if (adaptive) columns.insert(columns.end(), {"z1", "z2", "theta_v_norm", "theta_psi_norm"});
    std::erase_if(columns, [&](const std::string& c) {
      return std::find(drop.begin(), drop.end(), c) != drop.end();
    });
    const fs::path path =
        out_ / "runs" / fmt::format("{}_fault-{}.csv", controller, fault ? "on" : "off");
    std::ofstream csv(path);
    csv << fmt::format("{}\n", fmt::join(columns, ","));
    for (int k = 0; k <= 300; ++k) {
      const double t = 0.05 * k;
      const double gain = fault && t >= 5.0 && t < 10.0 ? 3.0 : 1.0;
      for (std::size_t c = 0; c < columns.size(); ++c) {
        double value = gain * 0.01 * (1.0 + static_cast<double>(c)) *
                       std::sin(2.0 * std::numbers::pi * 2.0 * t + static_cast<double>(c));
        if (columns[c] == "t_s") value = t;
        if (columns[c].starts_with("bound_")) value = 0.05 * std::exp(-t) + 0.01;
        if (columns[c].starts_with("theta_")) value = gain * (1.0 - std::exp(-t));
        csv << (c == 0 ? "" : ",") << fmt::format("{:.6g}", value);
      }
      csv << '\n';
    }
    return path;
  }

  fs::path out_;
};

TEST_F(FiguresTest, WritesEveryFigureAsPngAndSvg) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "no gnuplot with the pngcairo and svg terminals";
  const std::vector<FigureRun> runs = {{"afppf", false, WriteCsv("afppf", false, true)},
                                       {"afppf", true, WriteCsv("afppf", true, true)}};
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
  const std::vector<FigureRun> runs = {{"passive", false, WriteCsv("passive", false, false)}};
  FigureOptions options;
  options.svg = false;
  const std::vector<fs::path> images = WritePaperFigures(out_, runs, options);
  EXPECT_EQ(images.size(), std::size(kFigures) - 1);
  EXPECT_TRUE(fs::exists(out_ / "figures" / "fig10.png"));
  EXPECT_FALSE(fs::exists(out_ / "figures" / "fig11.gp"));
  EXPECT_FALSE(fs::exists(out_ / "figures" / "fig10.svg"));
}

TEST_F(FiguresTest, ScriptsReadTheCsvsByNameRelativeToTheFiguresFolder) {
  const std::vector<FigureRun> runs = {{"passive", false, WriteCsv("passive", false, false)},
                                       {"afppf", true, WriteCsv("afppf", true, true)}};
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
  const std::vector<FigureRun> runs = {{"afppf", true, WriteCsv("afppf", true, true)}};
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

TEST_F(FiguresTest, MissingCsvNamesTheFile) {
  const fs::path missing = out_ / "runs" / "backstepping_fault-on.csv";
  const std::vector<FigureRun> runs = {{"afppf", false, WriteCsv("afppf", false, true)},
                                       {"backstepping", true, missing}};
  try {
    WritePaperFigures(out_, runs, FigureOptions{});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(missing.string()));
  }
}

TEST_F(FiguresTest, MissingColumnNamesFileAndColumn) {
  const fs::path csv = WriteCsv("back-ppf", false, false, {"rsd_r"});
  try {
    WritePaperFigures(out_, {{"back-ppf", false, csv}}, FigureOptions{});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(csv.string()));
    EXPECT_THAT(e.what(), HasSubstr("'rsd_r'"));
  }
}

}  // namespace
}  // namespace suspsim
