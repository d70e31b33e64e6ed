// The HTML report of `suspsim compare`: the league in sortable tables and the ranks' spread.

#include <fmt/format.h>

#include "suspsim/report/html_reports.h"
#include "suspsim/sweep/sweep_html.h"

namespace suspsim::sweep {
namespace {

HtmlTable MeanRanks(const LeagueResult& league) {
  HtmlTable t;
  t.id = "mean-ranks";
  t.title = "Mean rank over the scenarios (1 = best)";
  t.note =
      "Each controller is ranked on every scenario per metric (a run that stopped early ranks "
      "last); click a column to sort by it.";
  t.columns = {"controller", "overall"};
  for (const LeagueMetric& m : LeagueMetrics()) t.columns.emplace_back(m.key);
  for (std::size_t c = 0; c < league.controllers.size(); ++c) {
    std::vector<HtmlCell> row{league.controllers[c], league.overall_mean_rank[c]};
    for (const double r : league.mean_ranks[c]) row.emplace_back(r);
    t.rows.push_back(std::move(row));
  }
  return t;
}

HtmlBoxPlotGroup RankSpread(const LeagueResult& league) {
  HtmlBoxPlotGroup g;
  g.id = "rank-spread";
  g.title = "Ranks over the scenarios";
  g.note = "One box per controller: its ranks on the scenarios of the league, per metric.";
  const auto metrics = LeagueMetrics();
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    HtmlBoxPlot plot;
    plot.id = fmt::format("ranks-{}", m);
    plot.title = std::string(metrics[m].title);
    plot.y_label = "rank (1 = best)";
    for (const std::string& controller : league.controllers) {
      std::vector<double> ranks;
      for (const LeagueEntry& e : league.entries) {
        if (e.controller == controller) ranks.push_back(e.ranks[m]);
      }
      plot.groups.emplace_back(controller, std::move(ranks));
    }
    g.charts.push_back(std::move(plot));
  }
  return g;
}

}  // namespace

HtmlReport LeagueHtmlReport(const LeagueResult& league, const std::string& frontier_csv) {
  HtmlReport report;
  report.title = "suspsim compare: the league";
  report.subtitle = fmt::format(
      "{} controllers on {} scenarios, each scored over its last "
      "metric window; lower is better on every metric.",
      league.controllers.size(), league.scenarios.size());
  report.sections.emplace_back(MeanRanks(league));
  report.sections.emplace_back(RankSpread(league));
  report.sections.emplace_back(
      HtmlTableFromCsv("league", "Every run: values and ranks (league.csv)", LeagueCsv(league)));
  if (!frontier_csv.empty()) {
    report.sections.emplace_back(
        HtmlTableFromCsv("frontier", "LQ trade-off curves (frontier.csv)", frontier_csv));
  }
  return report;
}

}  // namespace suspsim::sweep
