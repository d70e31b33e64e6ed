// Studies of the quarter and the full car: runs.csv names the model's own metrics (from its
// columns), each value is the one a direct RunCase of the same case reports, and the summary's
// RSD and RTF shares read the model's per-corner columns.

#include <algorithm>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "suspsim/io/run_case.h"
#include "suspsim/sweep/draws.h"
#include "suspsim/sweep/engine.h"
#include "suspsim/sweep/runs_csv.h"
#include "suspsim/sweep/study.h"
#include "suspsim/sweep/summary.h"

namespace suspsim::sweep {
namespace {

Study ModelStudy(const char* model) {
  const std::string toml = fmt::format(R"(
name = "{0}-study"
scenario = "{1}/scenarios/{0}/paper.toml"
controllers = ["passive", "back-ppf"]
faults = ["on"]
draws = 2
seed = 11
[set]
"simulation.duration_s" = 1.0
"metrics.windows[0].name" = "all"
"metrics.windows[0].end_s" = 1.0
"metrics.windows[1].name" = "late"
"metrics.windows[1].start_s" = 0.5
"metrics.windows[1].end_s" = 1.0
[[vary]]
key = "plant.truth.sprung_mass_kg"
apply = "scale"
uniform = {{ min = 0.9, max = 1.1 }}
)",
                                       model, SUSPSIM_SOURCE_DIR);
  return LoadStudyString(toml, "model-study.toml");
}

double Number(const std::string& field) { return std::stod(field); }

class SweepOfModel : public ::testing::TestWithParam<const char*> {};

TEST_P(SweepOfModel, RunsCsvHasTheModelsMetricsAsADirectRunReportsThem) {
  const std::string model = GetParam();
  const Study study = ModelStudy(GetParam());
  ASSERT_EQ(ModelName(study.base.model), model);
  const std::vector<std::string> columns = RunsCsvColumns(study);
  const std::string corner = model == "full" ? "_fl" : "";
  for (const std::string& name :
       std::vector<std::string>{"rms_z_s_ddot_m_per_s2@all", "wk_rms_z_s_ddot_m_per_s2@late",
                                "peak_rsd" + corner + "@all", "peak_rtf" + corner + "@late"}) {
    EXPECT_NE(std::find(columns.begin(), columns.end(), name), columns.end()) << name;
  }
  // the half car's names are not there
  EXPECT_EQ(std::find(columns.begin(), columns.end(), "rms_zs_ddot_m_per_s2@all"), columns.end());

  std::string text = RunsCsvHeader(study);
  for (long run = 0; run < 2; ++run) text += RunsCsvRows(study, ExecuteRun(study, run));
  const RunsTable table = ParseRunsCsv(text);
  ASSERT_EQ(table.rows.size(), 4u);  // two runs of two cases
  ASSERT_EQ(table.columns, columns);

  const std::vector<std::string> names = WindowMetricNames(study.base);
  ASSERT_GT(names.size(), 20u);
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<std::string>& row = table.rows[r];
    const long run = static_cast<long>(r / 2);
    const StudyCase& c = study.cases[r % 2];
    ASSERT_EQ(row[table.Column("controller")], CaseControllerName(c));
    ASSERT_EQ(row[table.Column("status")], "reached_end");
    const CaseRun direct = RunCase(CaseScenario(BuildRunScenario(study, DrawRun(study, run)), c));
    ASSERT_EQ(direct.report.model_windows.size(), study.base.metric_windows.size());
    for (const ModelWindowMetrics& w : direct.report.model_windows) {
      for (const std::string& name : names) {
        const std::string column = name + "@" + w.window.name;
        // written in the shortest exact form: the same double back
        EXPECT_EQ(Number(row[table.Column(column)]), w.At(name)) << column;
      }
    }
  }

  // the summary's shares of RSD > 1 and RTF > 1 from the model's corners, counted by hand
  const std::vector<CaseSummary> cases = SummarizeRuns(table);
  ASSERT_EQ(cases.size(), 2u);
  for (const CaseSummary& s : cases) {
    long rsd = 0;
    long rtf = 0;
    for (const std::vector<std::string>& row : table.rows) {
      if (row[table.Column("controller")] != s.controller) continue;
      bool rsd_over = false;
      bool rtf_over = false;
      for (std::size_t i = 0; i < table.columns.size(); ++i) {
        const std::string& name = table.columns[i];
        if (name.starts_with("peak_rsd") && Number(row[i]) > 1.0) rsd_over = true;
        if (name.starts_with("peak_rtf") && Number(row[i]) > 1.0) rtf_over = true;
      }
      rsd += rsd_over ? 1 : 0;
      rtf += rtf_over ? 1 : 0;
    }
    EXPECT_EQ(s.rsd_exceeded, rsd) << s.controller;
    EXPECT_EQ(s.rtf_exceeded, rtf) << s.controller;
  }
  // the paper's road lifts the passive car's wheels: the count is not trivially zero
  EXPECT_GT(cases.front().rtf_exceeded, 0);
}

INSTANTIATE_TEST_SUITE_P(QuarterAndFull, SweepOfModel, ::testing::Values("quarter", "full"));

// A study whose draws change the model's columns (lift-off on or off) leaves the metrics the
// header lacks out and those the run lacks empty, rather than shifting the columns.
TEST(SweepOfModel, ADrawThatChangesTheColumnsKeepsTheHeader) {
  Study study = ModelStudy("quarter");
  const std::size_t header = RunsCsvColumns(study).size();
  Scenario physics = study.base;
  physics.physics.tire = TireContact::kUnilateral;
  EXPECT_GT(WindowMetricNames(physics).size(), WindowMetricNames(study.base).size());
  // the rows of a run of the base scenario with lift-off on: as many fields as the header
  RunResult result = ExecuteRun(study, 0);
  const CaseRun with_physics = RunCase(CaseScenario(physics, study.cases[0]));
  result.cases[0].report = with_physics.report;
  const RunsTable table = ParseRunsCsv(RunsCsvHeader(study) + RunsCsvRows(study, result));
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0].size(), header);
  EXPECT_EQ(Number(table.rows[0][table.Column("rms_z_s_ddot_m_per_s2@all")]),
            with_physics.report.model_windows[0].At("rms_z_s_ddot_m_per_s2"));
}

// The full car's faults on one corner are faults of the case: a study may ask for them, and its
// "off" case has none of them (it kept them once, and ran the fault in both cases).
TEST(SweepOfModel, TheFaultOffCaseRemovesTheCornerFaults) {
  const Study study = LoadStudyString(fmt::format(R"(
name = "corner"
scenario = "{}/scenarios/full/one_sided_bump_corner_fault.toml"
controllers = ["back-ppf"]
faults = ["on", "off"]
)",
                                                  SUSPSIM_SOURCE_DIR),
                                      "corner.toml");
  ASSERT_TRUE(study.base.faults.empty());  // the scenario's fault is on a corner only
  ASSERT_FALSE(study.base.corner_faults.empty());
  ASSERT_EQ(study.cases.size(), 2u);
  for (const StudyCase& c : study.cases) {
    EXPECT_EQ(HasFaults(CaseScenario(study.base, c)), c.fault);
  }
}

// What a model lacks is refused when the study loads, not in every run: lqr (the half car's) is
// not among "all" and is refused by name, an outside law is refused, and the model is not a key
// to vary.
TEST(SweepOfModel, WhatTheModelLacksIsRefusedBeforeAnyRun) {
  const Study all =
      LoadStudyString(fmt::format("name = \"q\"\nscenario = \"{}/scenarios/quarter/paper.toml\"\n",
                                  SUSPSIM_SOURCE_DIR),
                      "q.toml");
  ASSERT_FALSE(all.cases.empty());
  for (const StudyCase& c : all.cases) {
    EXPECT_NE(c.controller, ControllerKind::kLqr);
    EXPECT_TRUE(c.fault);  // the scenario's fault is the default
  }
  const auto load = [](const std::string& extra) {
    return LoadStudyString(
        fmt::format("name = \"q\"\nscenario = \"{}/scenarios/quarter/paper.toml\"\n{}",
                    SUSPSIM_SOURCE_DIR, extra),
        "q.toml");
  };
  try {
    load("controllers = [\"passive\", \"lqr\"]\n");
    ADD_FAILURE() << "lqr on a quarter car was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("q.toml:3: controllers: \"lqr\" is not available for "
                                         "plant.model = \"quarter\""),
              std::string::npos)
        << e.what();
  }
  try {
    load("[[vary]]\nkey = \"plant.model\"\nvalues = [\"quarter\", \"full\"]\n");
    ADD_FAILURE() << "plant.model was varied";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("plant.model: the vehicle model is not varied"),
              std::string::npos)
        << e.what();
  }
  Study study = all;
  EXPECT_THROW(AddExternalContender(study, {"mine", [] { return std::shared_ptr<ExternalLaw>(); }}),
               std::invalid_argument);
}

}  // namespace
}  // namespace suspsim::sweep
