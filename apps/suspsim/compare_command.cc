// `suspsim compare`: controllers x scenarios -> league.csv, league.md, league.json and the
// league's figure, with --frontier the LQ trade-off curves (sweep/league.h; docs/baselines.md).
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "commands.h"
#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/scenario_overrides.h"
#include "suspsim/report/figures.h"
#include "suspsim/report/frontier_tables.h"
#include "suspsim/report/gnuplot_process.h"
#include "suspsim/simulation/csv_writer.h"
#include "suspsim/sweep/league.h"
#include "suspsim/sweep/sweep_html.h"

namespace suspsim::cli {

void AddCompareOptions(CLI::App& cmd, CompareOptions& o) {
  cmd.add_option("--out", o.out_dir,
                 "Output folder: league.csv, league.md, league.json; the figure league.png "
                 "with its data and script (league_ranks.csv, league_mean_ranks.csv, league.gp)")
      ->capture_default_str();
  cmd.add_option("--scenarios", o.scenarios_dir,
                 "The shipped scenarios folder (the paper case, the bump, ISO 8608 B/C/D at "
                 "50/72/100 km/h, the physical fault and the deployment scenarios)")
      ->capture_default_str();
  cmd.add_option("--controllers", o.controllers,
                 "Comma-separated controllers (default: every built-in law; `suspsim list "
                 "controllers`)")
      ->delimiter(',');
  cmd.add_option("--plugin", o.plugin,
                 "A controller plugin (suspsim/plugin.h) to add to the league as `plugin`");
  cmd.add_option("--plugin-param", o.plugin_params,
                 "A parameter of the plugin, KEY=VALUE (repeatable)");
  cmd.add_flag("--frontier", o.frontier,
               "Also the LQ trade-off curves on ISO 8608 class C at 20 m/s with the linear laws "
               "placed on them: frontier.csv, frontier_points.csv, frontier.md and the figure "
               "frontier.png (frontier.gp)");
  cmd.add_flag("--no-figures", o.no_figures,
               "Write the figures' data and gnuplot scripts but do not run gnuplot");
  cmd.add_flag("--html", o.html,
               "Also write OUT/report.html: one self-contained interactive page (the league in "
               "sortable tables, the spread of the ranks)");
  cmd.add_option("--threads", o.threads, "Runs at once (0: all cores)")->capture_default_str();
  cmd.add_flag("--quiet,-q", o.quiet, "No progress output");
}

namespace {

std::vector<ControllerKind> Controllers(const CompareOptions& o) {
  std::vector<ControllerKind> kinds;
  if (o.controllers.empty()) {
    for (const ControllerInfo& info : ControllerCatalogue()) {
      if (info.kind != ControllerKind::kPlugin) kinds.push_back(info.kind);
    }
  } else {
    for (const std::string& name : o.controllers) kinds.push_back(ParseControllerKind(name));
  }
  const bool listed = std::find(kinds.begin(), kinds.end(), ControllerKind::kPlugin) != kinds.end();
  if (!o.plugin.empty() && !listed) kinds.push_back(ControllerKind::kPlugin);
  if (listed && o.plugin.empty()) {
    throw std::invalid_argument("--controllers has plugin: --plugin PATH is required");
  }
  return kinds;
}

/// Draws OUT/NAME.png from OUT/NAME.gp; a failure is a notice, as for the sweep's figures.
void DrawFigure(const std::filesystem::path& out, const std::string& name) {
  try {
    RunGnuplotScript(out / (name + ".gp"), out, {out / (name + ".png")});
  } catch (const std::exception& e) {
    fmt::print(stderr, "suspsim compare: figure {}.png failed: {}\n", name, e.what());
  }
}

PluginConfig Plugin(const CompareOptions& o) {
  PluginConfig p;
  if (o.plugin.empty()) return p;
  p.path = std::filesystem::absolute(o.plugin).lexically_normal();
  for (const std::string& kv : o.plugin_params) ApplyPluginParam(p, kv);
  return p;
}

}  // namespace

int Compare(const CompareOptions& o) {
  if (o.html && !HtmlReportAvailable()) {
    fmt::print(stderr, "suspsim compare: --html: {}\n", HtmlUnavailableMessage());
    return kExitCannotWrite;
  }
  std::vector<sweep::LeagueScenario> scenarios;
  std::vector<ControllerKind> kinds;
  try {
    kinds = Controllers(o);
    scenarios = sweep::ShippedLeagueScenarios(o.scenarios_dir);
    const PluginConfig plugin = Plugin(o);
    for (sweep::LeagueScenario& s : scenarios) s.scenario.controller.plugin = plugin;
  } catch (const std::exception& e) {
    fmt::print(stderr, "suspsim compare: {}\n", e.what());
    return kExitBadInput;
  }
  const bool tty = isatty(fileno(stderr)) != 0;
  sweep::LeagueResult league;
  try {
    league = sweep::RunLeague(scenarios, kinds, o.threads, [&](int done, int total) {
      if (o.quiet) return;
      if (tty) {
        fmt::print(stderr, "\rsuspsim compare: {}/{} runs", done, total);
        if (done == total) fmt::print(stderr, "\n");
      } else if (done == total || done % 20 == 0) {
        fmt::print(stderr, "suspsim compare: {}/{} runs\n", done, total);
      }
    });
  } catch (const std::exception& e) {
    fmt::print(stderr, "suspsim compare: {}\n", e.what());
    return kExitBadInput;
  }
  try {
    const std::filesystem::path out(o.out_dir);
    std::filesystem::create_directories(out);
    WriteFileAtomically(out / "league.csv", sweep::LeagueCsv(league));
    WriteFileAtomically(out / "league.md", sweep::LeagueMarkdown(league));
    WriteFileAtomically(out / "league.json", sweep::LeagueJson(league));
    WriteFileAtomically(out / "league_ranks.csv", sweep::LeagueRankMatrixCsv(league, 1));
    WriteFileAtomically(out / "league_mean_ranks.csv", sweep::LeagueMeanRanksCsv(league));
    WriteFileAtomically(out / "league.gp", sweep::LeagueGnuplotScript(league));
    std::string frontier_csv;
    if (o.frontier) {
      // the nominal car and the laws' gains of the ISO scenario of the set
      const Scenario& iso = scenarios.at(3).scenario;  // iso8608_b_72kmh: the paper's car
      FrontierReport frontier = MakeFrontierReport(iso.nominal, iso.controller,
                                                   IsoRoadVelocityIntensity(256e-6, 20.0), 40);
      // the league's other laws by simulation on ISO C at 20 m/s (the shipped 72 km/h case)
      const Scenario& iso_c = scenarios.at(6).scenario;
      for (ControllerKind kind : kinds) {
        const std::string_view name = ControllerName(kind);
        bool linear = false;
        for (const FrontierPlacement& p : frontier.laws) linear = linear || p.controller == name;
        if (!linear) frontier.laws.push_back(SimulatedPlacement(iso_c, kind, frontier));
      }
      frontier_csv = FrontierCsv(frontier);
      WriteFileAtomically(out / "frontier.csv", frontier_csv);
      WriteFileAtomically(out / "frontier_points.csv", FrontierPointsCsv(frontier));
      WriteFileAtomically(out / "frontier.md", FrontierMarkdown(frontier));
      WriteFileAtomically(out / "frontier.gp", FrontierGnuplotScript());
      if (!o.quiet) fmt::print("{}", FrontierMarkdown(frontier));
    }
    if (o.html) {
      WriteHtmlReport(out / "report.html", sweep::LeagueHtmlReport(league, frontier_csv));
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "suspsim compare: {}\n", e.what());
    return kExitCannotWrite;
  }
  if (!o.no_figures) {
    if (!GnuplotAvailable()) {
      fmt::print(stderr,
                 "suspsim compare: figures skipped: no gnuplot with the pngcairo and svg "
                 "terminals on PATH (the .gp scripts are written; run gnuplot on them)\n");
    } else {
      const std::filesystem::path out(o.out_dir);
      DrawFigure(out, "league");
      if (o.frontier) DrawFigure(out, "frontier");
    }
  }
  if (!o.quiet) {
    // the mean-rank table: the markdown up to the first scenario
    const std::string md = sweep::LeagueMarkdown(league);
    fmt::print("{}", md.substr(0, md.find("\n## ", md.find("## Mean rank") + 1) + 1));
    fmt::print("{} runs in {:.1f} s; tables in {}\n", league.entries.size(), league.wall_time_s,
               o.out_dir);
  }
  return kExitOk;
}

}  // namespace suspsim::cli
