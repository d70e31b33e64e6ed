// The HTML report's page: decimation that keeps every peak, escaping of data text, section
// checks, CSV tables, and the shared controller styles.

#include "suspsim/report/html_report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "suspsim/report/controller_style.h"
#include "suspsim/report/html_reports.h"

namespace suspsim {
namespace {

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

HtmlLine Sine(std::size_t n, double t_end_s) {
  HtmlLine line;
  line.label = "sine";
  for (std::size_t i = 0; i < n; ++i) {
    const double t = t_end_s * static_cast<double>(i) / static_cast<double>(n - 1);
    line.t_s.push_back(t);
    line.value.push_back(std::sin(2.0 * std::numbers::pi * 7.0 * t));
  }
  return line;
}

TEST(HtmlDecimation, KeepsEveryPeakOfTheLine) {
  HtmlLine line = Sine(15001, 15.0);
  line.value[7777] = 42.0;  // a one-sample spike that plain thinning would most likely miss
  line.value[9001] = -17.0;
  const std::vector<double> d = DecimateMinMax(line, 0.0, 15.0, 1600);
  ASSERT_EQ(d.size(), 3200U);
  EXPECT_EQ(*std::max_element(d.begin(), d.end()), 42.0);
  EXPECT_EQ(*std::min_element(d.begin(), d.end()), -17.0);
  // every column keeps the extremes of its samples: the envelope of the curve is exact
  std::vector<double> lo(1600, INFINITY), hi(1600, -INFINITY);
  for (std::size_t i = 0; i < line.t_s.size(); ++i) {
    const auto col = static_cast<std::size_t>(std::min(line.t_s[i] / (15.0 / 1600), 1599.0));
    lo[col] = std::min(lo[col], line.value[i]);
    hi[col] = std::max(hi[col], line.value[i]);
  }
  for (std::size_t c = 0; c < 1600; ++c) {
    ASSERT_EQ(std::min(d[2 * c], d[2 * c + 1]), lo[c]) << "column " << c;
    ASSERT_EQ(std::max(d[2 * c], d[2 * c + 1]), hi[c]) << "column " << c;
  }
}

TEST(HtmlDecimation, ExtremesComeInTheOrderTheyOccur) {
  HtmlLine rising;
  HtmlLine falling;
  for (int i = 0; i < 100; ++i) {
    rising.t_s.push_back(i);
    rising.value.push_back(i);
    falling.t_s.push_back(i);
    falling.value.push_back(-i);
  }
  const auto up = DecimateMinMax(rising, 0.0, 99.0, 10);
  const auto down = DecimateMinMax(falling, 0.0, 99.0, 10);
  for (std::size_t c = 0; c < 10; ++c) {
    EXPECT_LT(up[2 * c], up[2 * c + 1]);
    EXPECT_GT(down[2 * c], down[2 * c + 1]);
  }
  const DecimatedGrid grid = FigureGrid(0.0, 99.0, 10);
  ASSERT_EQ(grid.t_s.size(), 20U);
  EXPECT_DOUBLE_EQ(grid.t_s[0], 0.25 * 9.9);
  EXPECT_DOUBLE_EQ(grid.t_s[19], 99.0 - 0.25 * 9.9);
}

TEST(HtmlDecimation, GapsWhereTheLineHasNoSamplesAndOneMarkerPerColumn) {
  HtmlLine points;
  points.kind = HtmlLine::Kind::kPoints;
  points.t_s = {0.5, 0.6, 0.7, 5.5};
  points.value = {0.1, -0.3, 0.2, 1.0};
  const auto d = DecimateMinMax(points, 0.0, 10.0, 10);
  EXPECT_EQ(d[0], -0.3);  // the largest |value| of the column
  EXPECT_TRUE(std::isnan(d[1]));
  EXPECT_TRUE(std::isnan(d[2]));  // column 1: no sample
  EXPECT_EQ(d[10], 1.0);
}

TEST(HtmlEscaping, DataTextCannotEndTheScriptBlock) {
  const std::string hostile = "</script><script>alert(1)</script><!-- & \u2028\u2029 ok";
  const std::string json = nlohmann::json(hostile).dump();
  const std::string escaped = EscapeJsonForScript(json);
  EXPECT_EQ(escaped.find('<'), std::string::npos);
  EXPECT_EQ(escaped.find('>'), std::string::npos);
  EXPECT_EQ(escaped.find('&'), std::string::npos);
  EXPECT_EQ(escaped.find("\u2028"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(escaped).get<std::string>(), hostile);  // the same value
}

HtmlTable SmallTable(std::string id) {
  HtmlTable t;
  t.id = std::move(id);
  t.title = "</script><b>title</b>";
  t.columns = {"a", "b"};
  t.rows = {{std::string("x"), 1.0}, {std::string("y"), std::nan("")}};
  return t;
}

TEST(HtmlPage, HostileTextAddsNoMarkupToThePage) {
  if (!HtmlReportAvailable()) GTEST_SKIP() << HtmlUnavailableMessage();
  HtmlReport plain;
  plain.title = "plain";
  plain.sections.emplace_back(SmallTable("t"));
  HtmlReport hostile = plain;
  hostile.title = "<script>alert(1)</script>";
  hostile.sections.emplace_back(
      HtmlText{"s", "<!--", "</script><img src=x onerror=alert(2)>", true});
  const std::string a = RenderHtmlReport(plain);
  const std::string b = RenderHtmlReport(hostile);
  for (const char* tag : {"</script", "<script", "<img", "<!--", "<b>"}) {
    EXPECT_EQ(Count(a, tag), Count(b, tag)) << tag;
  }
  EXPECT_EQ(Count(b, "<script"), 3U);  // the data block, uPlot and the report's own script
}

TEST(HtmlPage, RefusesBadIdsAndRaggedData) {
  if (!HtmlReportAvailable()) GTEST_SKIP() << HtmlUnavailableMessage();
  HtmlReport twice;
  twice.sections = {SmallTable("t"), SmallTable("t")};
  EXPECT_THROW(RenderHtmlReport(twice), std::invalid_argument);
  HtmlReport bad_id;
  bad_id.sections = {SmallTable("a b")};
  EXPECT_THROW(RenderHtmlReport(bad_id), std::invalid_argument);
  HtmlReport ragged;
  HtmlTable t = SmallTable("t");
  t.rows.push_back({std::string("only one")});
  ragged.sections = {t};
  EXPECT_THROW(RenderHtmlReport(ragged), std::invalid_argument);
  HtmlReport backwards;
  HtmlFigure f;
  f.id = "f";
  HtmlLine line;
  line.t_s = {0.0, 2.0, 1.0};
  line.value = {0.0, 0.0, 0.0};
  f.lines = {line};
  backwards.sections = {HtmlFigureGroup{"g", "g", "", {f}}};
  EXPECT_THROW(RenderHtmlReport(backwards), std::invalid_argument);
}

TEST(HtmlTables, CsvWithQuotesAndNumbers) {
  const HtmlTable t =
      HtmlTableFromCsv("t", "t", "name,value,note\n\"a, b\",1.5e-3,\"say \"\"hi\"\"\"\nc,x1,\n");
  ASSERT_EQ(t.columns.size(), 3U);
  ASSERT_EQ(t.rows.size(), 2U);
  EXPECT_EQ(std::get<std::string>(t.rows[0][0]), "a, b");
  EXPECT_EQ(std::get<double>(t.rows[0][1]), 1.5e-3);
  EXPECT_EQ(std::get<std::string>(t.rows[0][2]), "say \"hi\"");
  EXPECT_EQ(std::get<std::string>(t.rows[1][1]), "x1");  // not a number: kept as text
  EXPECT_THROW(HtmlTableFromCsv("t", "t", "a,b\n1,2,3\n"), std::invalid_argument);
}

TEST(ControllerStyles, SharedByTheFiguresAndTheReport) {
  EXPECT_EQ(DashPattern("(7,4)", 2.0), (std::vector<double>{14.0, 8.0}));
  EXPECT_TRUE(DashPattern("solid").empty());
  const std::vector<std::string> order =
      DrawingOrder({"zeta", "afppf", "passive", "alpha", "afppf", "back-ppf"});
  EXPECT_EQ(order, (std::vector<std::string>{"passive", "back-ppf", "afppf", "alpha", "zeta"}));
  EXPECT_EQ(StyleOfController(order, 2).colour, "#D55E00");  // afppf's own
  EXPECT_EQ(StyleOfController(order, 3).colour, "#CC79A7");  // first of the others
  EXPECT_EQ(StyleOfController(order, 4).colour, "#56B4E9");
}

}  // namespace
}  // namespace suspsim
