// Tests of the study statistics and summary (sweep/statistics.h, sweep/summary.h) against
// hand-computed values, and of runs.csv reading, resuming and sorting (sweep/runs_csv.h).
#include "suspsim/sweep/summary.h"

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "suspsim/sweep/runs_csv.h"
#include "suspsim/sweep/statistics.h"

namespace suspsim::sweep {
namespace {

using ::testing::HasSubstr;

TEST(SweepStatistics, PercentilesInterpolateBetweenRanks) {
  const std::vector<double> v{1.0, 2.0, 3.0, 4.0};
  // position (n - 1) p / 100 = 3 p / 100
  EXPECT_DOUBLE_EQ(Percentile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Percentile(v, 5.0), 1.15);
  EXPECT_DOUBLE_EQ(Percentile(v, 50.0), 2.5);
  EXPECT_DOUBLE_EQ(Percentile(v, 95.0), 3.85);
  EXPECT_DOUBLE_EQ(Percentile(v, 100.0), 4.0);
  EXPECT_DOUBLE_EQ(Percentile(std::vector<double>{7.0}, 95.0), 7.0);
}

TEST(SweepStatistics, SummarizeByHand) {
  // 4, 1, 3, 2 (+ a NaN, left out): mean 2.5; squares 2.25 + 2.25 + 0.25 + 0.25 = 5, / 3
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> values{4.0, 1.0, nan, 3.0, 2.0};
  const std::vector<long> runs{10, 11, 12, 13, 14};
  const Statistics s = Summarize(values, runs);
  EXPECT_EQ(s.count, 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.std_dev, std::sqrt(5.0 / 3.0));
  EXPECT_DOUBLE_EQ(s.p5, 1.15);
  EXPECT_DOUBLE_EQ(s.p50, 2.5);
  EXPECT_DOUBLE_EQ(s.p95, 3.85);
  EXPECT_DOUBLE_EQ(s.worst, 4.0);
  EXPECT_EQ(s.worst_run, 10);

  const Statistics one = Summarize(std::vector<double>{5.0}, std::vector<long>{3});
  EXPECT_DOUBLE_EQ(one.std_dev, 0.0);
  EXPECT_EQ(one.worst_run, 3);
  const Statistics none = Summarize(std::vector<double>{nan}, std::vector<long>{0});
  EXPECT_EQ(none.count, 0);
  EXPECT_TRUE(std::isnan(none.mean));
}

// A hand-made runs.csv: two cases, four runs; one run failed, one invalid.
constexpr std::string_view kTable =
    "run,draw,controller,fault,status,t_end_s,cause,plant.truth.sprung_mass_kg,"
    "rms_zs_ddot_m_per_s2@all,peak_abs_rsd_front@all,peak_abs_rsd_rear@all,"
    "peak_abs_rtf_front@all,peak_abs_rtf_rear@all,envelope_exits,envelope_exit_heave_s,"
    "envelope_exit_pitch_s,envelope_worst_ratio\n"
    "0,0,afppf,on,reached_end,1,,1300,0.1,0.5,0.2,0.3,0.4,0,0,0,0\n"
    "0,0,passive,on,reached_end,1,,1300,2,1.5,0.2,0.3,0.4,0,0,0,0\n"
    "1,1,afppf,on,reached_end,1,,1400,0.3,0.5,0.2,1.2,0.4,2,0.1,0,1.5\n"
    "1,1,passive,on,reached_end,1,,1400,4,0.5,0.2,0.3,0.4,0,0,0,0\n"
    "2,2,afppf,on,non_finite,0.5,\"NaN, at t = 0.5 s\",1500,0.2,0.5,1.1,0.3,0.4,1,0,0.2,3\n"
    "2,2,passive,on,reached_end,1,,1500,3,0.5,0.2,0.3,0.4,0,0,0,0\n"
    "3,3,afppf,on,invalid,,bad,-5,,,,,,,,,\n"
    "3,3,passive,on,invalid,,bad,-5,,,,,,,,,\n";

TEST(SweepSummary, SharesAndStatisticsPerCase) {
  const RunsTable table = ParseRunsCsv(kTable);
  ASSERT_EQ(table.rows.size(), 8u);
  EXPECT_EQ(table.rows[4][6], "NaN, at t = 0.5 s");  // a quoted field
  const std::vector<CaseSummary> cases = SummarizeRuns(table);
  ASSERT_EQ(cases.size(), 2u);
  const CaseSummary& afppf = cases[0];
  EXPECT_EQ(afppf.controller, "afppf");
  EXPECT_EQ(afppf.fault, "on");
  EXPECT_EQ(afppf.runs, 4);
  EXPECT_EQ(afppf.ok, 2);
  EXPECT_EQ(afppf.failed, 1);
  EXPECT_EQ(afppf.invalid, 1);
  EXPECT_EQ(afppf.envelope_exit, 2);  // runs 1 and 2 (a failed run's partial exits count)
  EXPECT_EQ(afppf.rsd_exceeded, 1);   // run 2, rear
  EXPECT_EQ(afppf.rtf_exceeded, 1);   // run 1, front
  EXPECT_DOUBLE_EQ(afppf.Share(afppf.failed), 0.25);
  // statistics over the ok runs 0 and 1 only
  ASSERT_EQ(afppf.metrics.front().first, "rms_zs_ddot_m_per_s2@all");
  const Statistics& acc = afppf.metrics.front().second;
  EXPECT_EQ(acc.count, 2);
  EXPECT_NEAR(acc.mean, 0.2, 1e-15);
  EXPECT_NEAR(acc.std_dev, std::sqrt(0.02), 1e-15);
  EXPECT_DOUBLE_EQ(acc.worst, 0.3);
  EXPECT_EQ(acc.worst_run, 1);
  const CaseSummary& passive = cases[1];
  EXPECT_EQ(passive.ok, 3);
  EXPECT_EQ(passive.rsd_exceeded, 1);
  EXPECT_DOUBLE_EQ(passive.metrics.front().second.mean, 3.0);
  EXPECT_DOUBLE_EQ(passive.metrics.front().second.p50, 3.0);
  EXPECT_DOUBLE_EQ(passive.metrics.front().second.p5, 2.1);  // position 2 x 0.05 in 2, 3, 4
  EXPECT_EQ(passive.metrics.front().second.worst_run, 1);

  Study study;
  study.name = "hand";
  const auto json = nlohmann::json::parse(SweepSummaryJson(study, cases));
  EXPECT_EQ(json["cases"][0]["controller"], "afppf");
  EXPECT_DOUBLE_EQ(json["cases"][0]["share_left_envelope"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(json["cases"][1]["metrics"]["rms_zs_ddot_m_per_s2@all"]["p95"].get<double>(),
                   3.9);
  const std::string md = SweepSummaryMarkdown(study, cases);
  EXPECT_THAT(md, HasSubstr("| afppf | on | 4 | 50.0 % | 25.0 % | 25.0 % | 25.0 % | 25.0 % |"));
}

TEST(SweepRunsCsv, QuotingAndTornLines) {
  EXPECT_EQ(CsvField("plain"), "plain");
  EXPECT_EQ(CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvField("say \"x\""), "\"say \"\"x\"\"\"");
  long dropped = 0;
  const RunsTable t = ParseRunsCsv("a,b\n1,2\n3\n4,\"5\n6\"\n7,8", &dropped);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1][1], "5\n6");
  EXPECT_EQ(dropped, 2);  // "3" (too few fields) and the torn "7,8"
}

TEST(SweepRunsCsv, SortKeepsTheCaseOrderOfARun) {
  const std::string sorted = SortRunsCsv("run,x\n2,a\n10,b\n1,c\n2,d\n");
  EXPECT_EQ(sorted, "run,x\n1,c\n2,a\n2,d\n10,b\n");
}

TEST(SweepRunsCsv, ResumeKeepsOnlyCompleteRuns) {
  Study study = LoadStudyString(R"(
name = "r"
scenario = "paper"
controllers = ["passive", "afppf"]
draws = 5
[[vary]]
key = "plant.truth.sprung_mass_kg"
uniform = { min = 1200.0, max = 1600.0 }
)",
                                "r.toml");
  const std::string header = RunsCsvHeader(study);
  const std::size_t columns = RunsCsvColumns(study).size();
  auto row = [&](long run, std::string_view controller) {
    std::string line = fmt::format("{},{},{},on,reached_end", run, run, controller);
    for (std::size_t i = 5; i < columns; ++i) line += ",1";
    return line + "\n";
  };
  const std::string text = header + row(3, "passive") + row(3, "afppf") + row(0, "passive") +
                           row(1, "afppf") + row(1, "passive") + "4,4,passive,on,reach";
  const ResumeState state = ReadForResume(study, text);
  EXPECT_EQ(state.done_runs, (std::set<long>{1, 3}));
  EXPECT_EQ(state.dropped_rows, 2);  // run 0 (afppf missing) and the torn line
  EXPECT_EQ(state.kept_text,
            header + row(3, "passive") + row(3, "afppf") + row(1, "afppf") + row(1, "passive"));
  EXPECT_THROW((void)ReadForResume(study, "run,other\n"), std::runtime_error);
}

}  // namespace
}  // namespace suspsim::sweep
