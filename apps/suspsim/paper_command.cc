#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "commands.h"
#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/io/scenario_overrides.h"
#include "suspsim/report/figures.h"
#include "suspsim/report/html_reports.h"
#include "suspsim/report/paper.h"
#include "suspsim/simulation/csv_writer.h"

namespace suspsim::cli {

void AddPaperOptions(CLI::App& cmd, PaperOptions& o) {
  cmd.add_option("--out", o.out_dir, "Output folder")->capture_default_str();
  cmd.add_flag("--no-figures", o.no_figures, "Skip the gnuplot figures");
  cmd.add_flag("--html", o.html,
               "Also write OUT/report.html: one self-contained interactive page (tables, "
               "zoomable figures 3-11, the scenario), for a browser, offline");
  cmd.add_option("--format", o.format,
                 "The per-run trajectories: csv (runs/STEM.csv) | hdf5 (runs/STEM.h5; the CSVs "
                 "too unless --no-figures, for the figures' gnuplot scripts)")
      ->check(CLI::IsMember({"csv", "hdf5"}))
      ->capture_default_str();
  cmd.add_option("--integrator", o.integrator, "dopri5 (default) | rk4 (fixed 1e-4 s)")
      ->check(CLI::IsMember({"dopri5", "rk4"}));
  cmd.add_option("--set", o.sets,
                 "Set a key of the paper scenario, KEY=VALUE (repeatable), e.g. "
                 "simulation.control_period_s=0.001; the scenario written to OUT says so");
  cmd.add_flag("--quiet,-q", o.quiet, "No progress output");
  cmd.add_option("--chain", o.chain,
                 "ideal: the paper's world (continuous control, exact state, ideal actuators); "
                 "deployed: the deployment chain of a real car (docs/deployment.md), written "
                 "to OUT/deployed; both: the two, side by side")
      ->check(CLI::IsMember({"ideal", "deployed", "both"}))
      ->capture_default_str();
}

namespace {

/// A bar on a terminal, plain lines otherwise.
void ShowProgress(int done, int total, const PaperCase& c, bool tty) {
  const std::string what = fmt::format(
      "{} fault {}: {} ({:.0f} ms)", ControllerName(c.controller), c.fault ? "on" : "off",
      TerminationName(c.result.status.reason), 1e3 * c.report.wall_time_s);
  if (tty) {
    const int width = 30;
    const int filled = width * done / total;
    fmt::print(stderr, "\r[{}{}] {:2}/{} {:<48}", std::string(filled, '#'),
               std::string(width - filled, '.'), done, total, what);
    if (done == total) fmt::print(stderr, "\n");
  } else {
    fmt::print(stderr, "suspsim paper: {}/{} {}\n", done, total, what);
  }
}

}  // namespace

namespace {

/// One chain's comparison: its cases, tables and figures in `out`. A run that stops early is
/// a result in the deployment chain (its status is in the tables): `stops_are_results`.
int PaperChain(const PaperOptions& o, Scenario scenario, const std::filesystem::path& out,
               bool stops_are_results, const std::string& chain) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.integrator == "rk4") scenario.simulation.integrator = IntegratorKind::kRungeKutta4;
  try {
    for (const std::string& a : o.sets) ApplySetOverride(scenario, a);
    Validate(scenario);
  } catch (const std::exception& e) {
    fmt::print(stderr, "suspsim paper: {}\n", e.what());
    return kExitBadInput;
  }
  if (o.html && !HtmlReportAvailable()) {
    fmt::print(stderr, "suspsim paper: --html: {}\n", HtmlUnavailableMessage());
    return kExitCannotWrite;
  }
  const bool tty = !o.quiet && ::isatty(STDERR_FILENO) != 0;

  std::vector<PaperCase> cases;
  try {
    cases = RunPaperCases(scenario, [&](int done, int total, const PaperCase& c) {
      if (!o.quiet) ShowProgress(done, total, c, tty);
    });
  } catch (const std::exception& e) {
    fmt::print(stderr, "suspsim paper: {}\n", e.what());
    return kExitBadInput;
  }
  const double sim_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  bool gnuplot_missing = false;
  bool drawing = false;
  PaperOutputOptions output;
  output.figures = !o.no_figures;
  if (o.format == "hdf5") output.trajectories = TrajectoryFormat::kHdf5;
  output.before_figures = [&] {
    if (!GnuplotAvailable()) {
      gnuplot_missing = true;
      return false;
    }
    if (tty) fmt::print(stderr, "drawing figures 3-11 with gnuplot ...");
    drawing = true;
    return true;
  };
  try {
    const auto images = WritePaperOutputs(out, cases, scenario, output);
    if (drawing && tty) fmt::print(stderr, " {} images\n", images.size());
  } catch (const std::exception& e) {
    // A figure error ends the "drawing figures" line first.
    fmt::print(stderr, "{}suspsim paper: {}\n", drawing ? "\n" : "", e.what());
    return kExitCannotWrite;
  }
  if (o.html) {
    try {
      const auto h0 = std::chrono::steady_clock::now();
      const std::string page = RenderHtmlReport(PaperHtmlReport(cases, scenario, chain));
      WriteFileAtomically(out / "report.html", page);
      if (!o.quiet) {
        fmt::print(stderr, "suspsim paper: report.html ({:.1f} MB) in {:.2f} s\n",
                   static_cast<double>(page.size()) / 1e6,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - h0).count());
      }
    } catch (const std::exception& e) {
      fmt::print(stderr, "suspsim paper: report.html: {}\n", e.what());
      return kExitCannotWrite;
    }
  }
  if (gnuplot_missing) {
    fmt::print(stderr,
               "suspsim paper: gnuplot with the pngcairo and svg terminals is not on PATH; "
               "figures skipped (install gnuplot-nox, or pass --no-figures)\n");
    return kExitCannotWrite;
  }
  const double total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.quiet) {
    fmt::print("suspsim paper: {} simulations in {:.2f} s, everything in {:.2f} s; wrote {}\n",
               cases.size(), sim_s, total_s, out.string());
  }
  bool all_ok = true;
  for (const PaperCase& c : cases) {
    all_ok = all_ok && c.result.status.ok();
    if (!c.result.status.ok() && stops_are_results && !o.quiet) {
      fmt::print("  {} fault {}: {}\n", ControllerName(c.controller), c.fault ? "on" : "off",
                 c.result.status.message);
    }
  }
  return all_ok || stops_are_results ? kExitOk : kExitStoppedEarly;
}

}  // namespace

int Paper(const PaperOptions& o) {
  const std::filesystem::path out(o.out_dir);
  int code = kExitOk;
  if (o.chain != "deployed") code = PaperChain(o, BuiltinScenario("paper"), out, false, "ideal");
  // both chains run whatever the first gave; the worse exit code is returned
  if (o.chain != "ideal" && code != kExitBadInput) {
    const int deployed = PaperChain(o, DeployedVariant(BuiltinScenario("paper")), out / "deployed",
                                    true, "deployed");
    if (code == kExitOk) code = deployed;
  }
  return code;
}

}  // namespace suspsim::cli
