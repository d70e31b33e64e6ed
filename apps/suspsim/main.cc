// suspsim: command-line front end. Parse, build the scenario, simulate, write. Nothing else.
//
// Exit codes: 0 success (envelope exits are reported, not errors), 1 usage error,
// 2 bad input (scenario, parameters, files), 3 the simulation stopped early (numerical
// failure, wall-clock budget or a physically invalid state; the partial trajectory is written), 4
// output could not be written.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "commands.h"
#include "mpi_sweep.h"

int main(int argc, char** argv) {
  suspsim::cli::HandOverToMpiBuild(argv);
  CLI::App app{
      "suspsim: active suspension simulator of the quarter, half and full car (adaptive fuzzy "
      "PPF fault-tolerant control and its comparison laws).\n"
      "Exit codes: 0 ok, 1 usage, 2 bad input, 3 simulation stopped early, 4 cannot write "
      "output."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "suspsim 0.1.0");

  suspsim::cli::RunOptions run;
  CLI::App* run_cmd = app.add_subcommand("run", "Simulate one scenario with one controller");
  suspsim::cli::AddRunOptions(*run_cmd, run);

  std::string list_what = "controllers";
  CLI::App* list_cmd = app.add_subcommand("list", "List controllers or built-in scenarios");
  list_cmd->add_option("what", list_what, "controllers | scenarios")
      ->check(CLI::IsMember({"controllers", "scenarios"}));

  suspsim::cli::DumpOptions dump;
  CLI::App* dump_cmd = app.add_subcommand(
      "dump", "Print the fully resolved scenario (a built-in name or a .toml file) as TOML");
  dump_cmd->add_option("scenario", dump.scenario, "Built-in name (e.g. paper) or FILE.toml")
      ->required();
  dump_cmd
      ->add_option("--chain", dump.chain,
                   "ideal: as it is; deployed: in the deployment chain of a real car "
                   "(docs/deployment.md)")
      ->check(CLI::IsMember({"ideal", "deployed"}))
      ->capture_default_str();
  dump_cmd->add_option("--set", dump.sets,
                       "Set a scenario key, KEY=VALUE (repeatable, after --chain), e.g. "
                       "faults.front[0].effectiveness=0.5");

  suspsim::cli::PaperOptions paper;
  CLI::App* paper_cmd = app.add_subcommand(
      "paper", "Reproduce the paper: every controller, fault off and on, summary and figures");
  suspsim::cli::AddPaperOptions(*paper_cmd, paper);

  suspsim::cli::SweepOptions sweep;
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep", "Run a study: Monte Carlo and grid sweeps over scenario values (docs/sweeps.md)");
  suspsim::cli::AddSweepOptions(*sweep_cmd, sweep);

  suspsim::cli::CompareOptions compare;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare", "League table: every controller on the shipped scenarios, ranked on each metric");
  suspsim::cli::AddCompareOptions(*compare_cmd, compare);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : suspsim::cli::kExitUsage;
  }

  if (*list_cmd) return suspsim::cli::List(list_what);
  if (*run_cmd) return suspsim::cli::Run(run);
  if (*dump_cmd) return suspsim::cli::Dump(dump);
  if (*paper_cmd) return suspsim::cli::Paper(paper);
  if (*sweep_cmd) return suspsim::cli::Sweep(sweep);
  if (*compare_cmd) return suspsim::cli::Compare(compare);
  return suspsim::cli::kExitUsage;
}
