// The HDF5 trajectory files (hdf5_trajectory.h), read back through the libhdf5 C API
// (tests/support/hdf5_reader.h): the same columns in the same order as the CSV of the same run,
// the same numbers to the CSV's ten digits, a units attribute on every dataset, chunked and
// extendible datasets, and files that appear whole or not at all.

#include "suspsim/io/hdf5_trajectory.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "support/hdf5_reader.h"
#include "support/temp_folder.h"
#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/column_units.h"
#include "suspsim/io/run_case.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/simulation/csv_writer.h"

namespace suspsim {
namespace {

namespace fs = std::filesystem;
using testing::Hdf5Reader;

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A CSV as its header and its cells, as text.
struct CsvText {
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;
};

CsvText ParseCsv(const std::string& text) {
  CsvText csv;
  std::istringstream in(text);
  std::string line;
  const auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::istringstream row(l);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    return cells;
  };
  std::getline(in, line);
  csv.names = split(line);
  while (std::getline(in, line)) csv.rows.push_back(split(line));
  return csv;
}

/// A fresh folder per test (dir_), removed at the end.
class Hdf5TrajectoryTest : public testing::TempFolderTest {};

/// The deployment chain (the physics' and the estimate's columns) with afppf-ftc (ten signals)
/// for 5 s: 5001 rows, more than one chunk.
Scenario FullColumnsScenario() {
  Scenario s = DeployedVariant(BuiltinScenario("paper"));
  s.controller.kind = ControllerKind::kAfppfFtc;
  s.simulation.duration_s = 5.0;
  return s;
}

TEST_F(Hdf5TrajectoryTest, ARunReadsBackAsItsCsvColumnByColumn) {
  const Scenario s = FullColumnsScenario();
  CaseOptions options;
  options.trajectory_csv = dir_ / "trajectory.csv";
  options.trajectory_hdf5 = dir_ / "trajectory.h5";
  const CaseRun run = RunCase(s, options);
  ASSERT_TRUE(run.status.ok()) << run.status.message;
  EXPECT_EQ(Listing(), "trajectory.csv;trajectory.h5;");

  const CsvText csv = ParseCsv(ReadAll(options.trajectory_csv));
  ASSERT_EQ(csv.rows.size(), 5001U);
  const Hdf5Reader h5(options.trajectory_hdf5);
  ASSERT_EQ(h5.Members("/"), csv.names) << "the datasets are not the CSV's columns in order";
  ASSERT_GT(csv.names.size(), 38U + 4U + 8U);
  for (std::size_t c = 0; c < csv.names.size(); ++c) {
    const std::string& name = csv.names[c];
    const std::vector<double> values = h5.Doubles("/" + name);
    ASSERT_EQ(values.size(), csv.rows.size()) << name;
    for (std::size_t i = 0; i < values.size(); ++i) {
      // the CSV holds the value to ten digits: the HDF5 value printed so gives the CSV's text
      std::string printed;
      detail::AppendCsvNumber(printed, values[i]);
      ASSERT_EQ(printed, csv.rows[i][c]) << name << " at row " << i;
      // and the text read back is within its rounding of the stored double
      const double parsed = std::strtod(csv.rows[i][c].c_str(), nullptr);
      ASSERT_LE(std::abs(parsed - values[i]), 5e-10 * std::abs(values[i])) << name << " row " << i;
    }
    const std::optional<std::string> units = h5.TextAttribute("/" + name, "units");
    ASSERT_TRUE(units.has_value()) << name << " has no units attribute";
    EXPECT_EQ(*units, ColumnUnit(name).value_or("no rule")) << name;
  }
  EXPECT_EQ(h5.TextAttribute("/t_s", "units"), "s");
  EXPECT_EQ(h5.TextAttribute("/Fpsi_Nm", "units"), "N m");
  EXPECT_EQ(h5.TextAttribute("/rsd_f", "units"), "1");
}

TEST_F(Hdf5TrajectoryTest, TheFileNamesItsCaseAndItsWriter) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = ControllerKind::kBacksteppingPpf;
  s.simulation.duration_s = 0.2;
  CaseOptions options;
  options.trajectory_hdf5 = dir_ / "with_fault.h5";
  ASSERT_TRUE(RunCase(s, options).status.ok());
  s.faults = FaultSchedule{};
  s.controller.kind = ControllerKind::kPassive;
  options.trajectory_hdf5 = dir_ / "without_fault.h5";
  ASSERT_TRUE(RunCase(s, options).status.ok());

  const Hdf5Reader with(dir_ / "with_fault.h5");
  EXPECT_EQ(with.TextAttribute("/", "scenario"), "paper");
  EXPECT_EQ(with.TextAttribute("/", "controller"), "back-ppf");
  EXPECT_EQ(with.TextAttribute("/", "fault"), "on");
  const std::optional<std::string> version = with.TextAttribute("/", "suspsim_version");
  ASSERT_TRUE(version.has_value());
  // MAJOR.MINOR.PATCH (no std::regex: g++ 12 warns inside <regex> under -O1 with sanitizers)
  const auto is_version = [](std::string_view v) {
    int parts = 0;
    while (true) {
      const std::size_t dot = v.find('.');
      const std::string_view part = v.substr(0, dot);
      if (part.empty() || part.find_first_not_of("0123456789") != std::string_view::npos) {
        return false;
      }
      ++parts;
      if (dot == std::string_view::npos) return parts == 3;
      v.remove_prefix(dot + 1);
    }
  };
  EXPECT_TRUE(is_version(*version)) << *version;
  const Hdf5Reader without(dir_ / "without_fault.h5");
  EXPECT_EQ(without.TextAttribute("/", "controller"), "passive");
  EXPECT_EQ(without.TextAttribute("/", "fault"), "off");
  // a passive run has no signal columns: the fixed 38 only
  EXPECT_EQ(without.Members("/").size(), 38U);
  EXPECT_EQ(without.Doubles("/t_s").size(), 201U);
}

// The datasets grow chunk by chunk from a buffer of one chunk: chunked, unlimited, with chunks
// of kHdf5ChunkRows rows for a run longer than that and of the run's rows for a shorter one.
TEST_F(Hdf5TrajectoryTest, DatasetsAreChunkedAndExtendible) {
  Scenario s = BuiltinScenario("paper");
  s.simulation.duration_s = 9.0;  // 9001 rows: two full chunks and part of a third
  CaseOptions options;
  options.trajectory_hdf5 = dir_ / "long.h5";
  ASSERT_TRUE(RunCase(s, options).status.ok());
  s.simulation.duration_s = 0.5;
  options.trajectory_hdf5 = dir_ / "short.h5";
  ASSERT_TRUE(RunCase(s, options).status.ok());

  const Hdf5Reader h5(dir_ / "long.h5");
  for (const std::string& name : h5.Members("/")) {
    const Hdf5Reader::Layout layout = h5.DatasetLayout("/" + name);
    EXPECT_EQ(layout.chunk_rows, static_cast<std::int64_t>(kHdf5ChunkRows)) << name;
    EXPECT_TRUE(layout.unlimited) << name;
  }
  const std::vector<double> t = h5.Doubles("/t_s");
  ASSERT_EQ(t.size(), 9001U);
  for (std::size_t i = 0; i < t.size(); ++i) {
    ASSERT_NEAR(t[i], 1e-3 * static_cast<double>(i), 1e-12) << "row " << i;
  }
  const Hdf5Reader short_run(dir_ / "short.h5");
  EXPECT_EQ(short_run.DatasetLayout("/z_s_m").chunk_rows, 501);
  EXPECT_EQ(short_run.Doubles("/z_s_m").size(), 501U);
}

// A stored trajectory (the paper's runs/, the sweep) is written as the streamed one: byte for
// byte, since the files carry no time stamps.
TEST_F(Hdf5TrajectoryTest, AStoredTrajectoryGivesTheStreamedFile) {
  Scenario s = FullColumnsScenario();
  s.simulation.duration_s = 4.5;
  CaseOptions options;
  options.trajectory_hdf5 = dir_ / "streamed.h5";
  options.keep_trajectory = true;
  const CaseRun run = RunCase(s, options);
  ASSERT_TRUE(run.status.ok());
  WriteTrajectoryHdf5(dir_ / "stored.h5", run.trajectory,
                      HalfCarColumns(s.heave_envelope, s.pitch_envelope, ExtraColumnsOf(s)),
                      CaseAttributes(s));
  const std::string streamed = ReadAll(dir_ / "streamed.h5");
  ASSERT_GT(streamed.size(), 4501U * 8U * 50U);
  EXPECT_TRUE(streamed == ReadAll(dir_ / "stored.h5"));
}

TEST_F(Hdf5TrajectoryTest, AFolderThatDoesNotExistThrowsAndLeavesNothing) {
  Scenario s = BuiltinScenario("paper");
  s.simulation.duration_s = 0.1;
  CaseOptions options;
  options.trajectory_hdf5 = dir_ / "no_such_folder" / "trajectory.h5";
  EXPECT_THROW(RunCase(s, options), OutputError);
  EXPECT_EQ(Listing(), "");
}

// Destroyed without Commit (an exception in the run, say): neither the file nor a temporary.
TEST_F(Hdf5TrajectoryTest, WithoutCommitNoFileAndNoTemporaryStay) {
  const fs::path path = dir_ / "trajectory.h5";
  {
    Hdf5TrajectoryWriter writer(path, HalfCarColumns({}, {}), {{"scenario", std::string("x")}});
    writer.Begin(StreamInfo{{}, 10000, 1e-3});
    Sample s;
    for (int i = 0; i < 5000; ++i) {  // a chunk written, part of the next one buffered
      s.t_s = 1e-3 * i;
      writer.Consume(s);
    }
    EXPECT_NE(Listing(), "") << "the temporary should exist while writing";
    EXPECT_FALSE(fs::exists(path));
  }
  EXPECT_EQ(Listing(), "");
}

// The path cannot take the file (a folder with something in it): Commit throws OutputError
// naming the path, the folder stays, and the temporary is removed.
TEST_F(Hdf5TrajectoryTest, ACommitThatCannotRenameLeavesNoTemporary) {
  const fs::path path = dir_ / "trajectory.h5";
  fs::create_directories(path / "occupied");
  Scenario s = BuiltinScenario("paper");
  s.simulation.duration_s = 0.1;
  CaseOptions options;
  options.trajectory_hdf5 = path;
  try {
    RunCase(s, options);
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("trajectory.h5"), std::string::npos) << e.what();
  }
  EXPECT_EQ(Listing(), "trajectory.h5;");
  EXPECT_TRUE(fs::is_directory(path / "occupied"));
}

// The archive of many trajectories: groups with their attributes, datasets in column order, a
// group without datasets, and a name used twice refused.
TEST_F(Hdf5TrajectoryTest, AnArchiveHoldsAGroupPerTrajectory) {
  Scenario s = BuiltinScenario("paper");
  s.simulation.duration_s = 0.3;
  s.controller.kind = ControllerKind::kBackstepping;
  CaseOptions options;
  options.keep_trajectory = true;
  options.trajectory_csv = dir_ / "reference.csv";
  const CaseRun run = RunCase(s, options);
  const fs::path path = dir_ / "archive.h5";
  {
    Hdf5TrajectoryArchive archive(path, {{"study", std::string("test")}});
    archive.AddGroup("run_000001", {{"run", std::int64_t{1}}, {"road.amplitude_m", 0.25}});
    archive.AddTrajectory("run_000001/backstepping_fault-on", {{"status", std::string("ok")}},
                          run.trajectory, HalfCarColumns(s.heave_envelope, s.pitch_envelope));
    archive.AddGroup("run_000001/passive_fault-on", {{"status", std::string("invalid")}});
    EXPECT_THROW(archive.AddGroup("run_000001", {}), OutputError);
    EXPECT_THROW(archive.AddGroup("run_000002/passive_fault-on", {}), OutputError);
    EXPECT_FALSE(fs::exists(path)) << "in place before Commit";
    archive.Commit();
  }
  EXPECT_EQ(Listing(), "archive.h5;reference.csv;");
  const Hdf5Reader h5(path);
  EXPECT_EQ(h5.Members("/"), std::vector<std::string>{"run_000001"});
  EXPECT_EQ(h5.TextAttribute("/", "study"), "test");
  EXPECT_EQ(h5.IntegerAttribute("/run_000001", "run"), 1);
  EXPECT_EQ(h5.NumberAttribute("/run_000001", "road.amplitude_m"), 0.25);
  EXPECT_EQ(h5.Members("/run_000001"),
            (std::vector<std::string>{"backstepping_fault-on", "passive_fault-on"}));
  EXPECT_TRUE(h5.Members("/run_000001/passive_fault-on").empty());
  const std::string group = "/run_000001/backstepping_fault-on";
  EXPECT_EQ(h5.TextAttribute(group, "status"), "ok");
  const CsvText csv = ParseCsv(ReadAll(dir_ / "reference.csv"));
  ASSERT_EQ(h5.Members(group), csv.names);
  const std::vector<double> z = h5.Doubles(group + "/z_s_m");
  ASSERT_EQ(z.size(), run.trajectory.samples.size());
  for (std::size_t i = 0; i < z.size(); ++i) EXPECT_EQ(z[i], run.trajectory.samples[i].x[0]);
}

TEST_F(Hdf5TrajectoryTest, AnArchiveWithoutCommitLeavesNothing) {
  {
    Hdf5TrajectoryArchive archive(dir_ / "archive.h5", {});
    archive.AddGroup("run_000000", {});
  }
  EXPECT_EQ(Listing(), "");
}

}  // namespace
}  // namespace suspsim

namespace suspsim {
namespace {

// The quarter and the full car's HDF5 trajectory (Hdf5RowWriter): the CSV's columns in order,
// each the kept run's values exactly (the same rows feed both), with its units; the root
// names the case, the full car's corner fault included. With lift-off, end stops and a force
// limit on, so that every column a model can write is there.
class Hdf5VehicleTrajectoryTest : public testing::TempFolderTest,
                                  public ::testing::WithParamInterface<const char*> {};

TEST_P(Hdf5VehicleTrajectoryTest, ReadsBackAsTheKeptColumns) {
  const std::string file = GetParam();
  Scenario s = LoadScenarioFile(std::string(SUSPSIM_SOURCE_DIR) + "/scenarios/" + file);
  s.controller.kind = ControllerKind::kBacksteppingPpf;
  s.physics.tire = TireContact::kUnilateral;
  s.physics.end_stops = EndStops::kProgressive;
  s.actuators.max_force_N = 3000.0;
  s.simulation.duration_s = 5.0;  // 5001 rows: more than one chunk
  CaseOptions options;
  options.trajectory_csv = dir_ / "trajectory.csv";
  options.trajectory_hdf5 = dir_ / "trajectory.h5";
  options.keep_trajectory = true;
  const CaseRun run = RunCase(s, options);
  ASSERT_TRUE(run.status.ok()) << run.status.message;
  EXPECT_EQ(Listing(), "trajectory.csv;trajectory.h5;");

  const CsvText csv = ParseCsv(ReadAll(options.trajectory_csv));
  const Hdf5Reader h5(options.trajectory_hdf5);
  ASSERT_EQ(h5.Members("/"), csv.names);
  ASSERT_EQ(csv.names, run.model_trajectory.columns);
  ASSERT_EQ(csv.rows.size(), 5001U);
  for (const std::string& name : csv.names) {
    EXPECT_EQ(h5.Doubles("/" + name), run.model_trajectory.Column(name)) << name;
    EXPECT_EQ(h5.TextAttribute("/" + name, "units"), ColumnUnit(name).value_or("no rule")) << name;
  }
  EXPECT_EQ(h5.TextAttribute("/", "scenario"), s.name);
  EXPECT_EQ(h5.TextAttribute("/", "controller"), "back-ppf");
  EXPECT_EQ(h5.TextAttribute("/", "fault"), HasFaults(s) ? "on" : "off");
}

INSTANTIATE_TEST_SUITE_P(QuarterAndFull, Hdf5VehicleTrajectoryTest,
                         ::testing::Values("quarter/paper.toml",
                                           "full/one_sided_bump_corner_fault.toml"),
                         [](const ::testing::TestParamInfo<const char*>& p) {
                           return std::string(p.param).starts_with("quarter") ? "quarter" : "full";
                         });

}  // namespace
}  // namespace suspsim
