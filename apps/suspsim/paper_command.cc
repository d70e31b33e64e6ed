#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "commands.h"

namespace suspsim::cli {

void AddPaperOptions(CLI::App& cmd, PaperOptions& o) {
  cmd.add_option("--out", o.out_dir, "Output folder")->capture_default_str();
  cmd.add_flag("--no-figures", o.no_figures, "Skip the gnuplot figures");
  cmd.add_option("--integrator", o.integrator, "dopri5 (default) | rk4")
      ->check(CLI::IsMember({"dopri5", "rk4"}));
  cmd.add_flag("--quiet,-q", o.quiet, "No progress output");
}

int Paper(const PaperOptions&) {
  fmt::print(stderr, "suspsim paper: not implemented yet\n");
  return kExitUsage;
}

}  // namespace suspsim::cli
