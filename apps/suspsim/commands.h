#pragma once
// The subcommands of the CLI; each parses nothing itself and calls the library.

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace suspsim::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitUsage = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitStoppedEarly = 3;
inline constexpr int kExitCannotWrite = 4;

struct RunOptions {
  std::string scenario_file;      // positional FILE (TOML) or built-in name, optional
  std::string scenario{"paper"};  // built-in name or .toml file
  std::string controller;         // empty: the scenario's
  std::string fault{"scenario"};  // on | off | scenario
  std::string out_dir;            // empty: no files
  std::string format{"csv"};      // csv | hdf5: the trajectory file of out_dir
  std::string integrator;         // empty: the scenario's
  double step_s{0.0};
  double rtol{0.0};
  double duration_s{0.0};
  std::string arms;                // constant | exact
  std::vector<std::string> gains;  // KEY=VALUE, of the controller's table
  std::vector<std::string> sets;   // KEY=VALUE, any scenario key
  bool quiet{false};
  bool html{false};  // OUT/report.html
};
void AddRunOptions(CLI::App& cmd, RunOptions& options);
int Run(const RunOptions& options);

int List(const std::string& what);

struct PaperOptions {
  std::string out_dir{"paper-out"};
  bool no_figures{false};
  std::string format{"csv"};  // csv | hdf5: the per-run trajectories
  std::string integrator;
  std::vector<std::string> sets;  // KEY=VALUE, any key of the paper scenario
  bool quiet{false};
  std::string chain{"ideal"};  // ideal | deployed | both
  bool html{false};            // OUT/report.html (html_report.h)
};
void AddPaperOptions(CLI::App& cmd, PaperOptions& options);
int Paper(const PaperOptions& options);

/// Prints the fully resolved scenario (a built-in name or a .toml file) as TOML.
struct DumpOptions {
  std::string scenario;        // a built-in name or a .toml file
  std::string chain{"ideal"};  // ideal | deployed
  std::vector<std::string> sets;
};
int Dump(const DumpOptions& options);

struct SweepOptions {
  std::string study_file;
  std::string out_dir;
  long draws{0};   // 0: the study's
  int threads{0};  // 0: all cores
  bool resume{false};
  bool keep_trajectories{false};  // every run's trajectories in OUT/trajectories.h5
  bool no_figures{false};
  bool html{false};  // OUT/report.html
  bool quiet{false};
  long stop_after{0};  // hidden, for tests: stop after this many runs (0: never)
};
void AddSweepOptions(CLI::App& cmd, SweepOptions& options);
/// `suspsim sweep` (apps/suspsim/sweep_command.cc; docs/sweeps.md).
int Sweep(const SweepOptions& options);

struct CompareOptions {
  std::string out_dir{"compare-out"};
  std::string scenarios_dir{"scenarios"};
  std::vector<std::string> controllers;  // empty: every built-in law
  std::string plugin;                    // a plugin library to add
  std::vector<std::string> plugin_params;
  int threads{0};
  bool frontier{false};  // also the LQ trade-off curves
  bool no_figures{false};
  bool html{false};  // OUT/report.html
  bool quiet{false};
};
void AddCompareOptions(CLI::App& cmd, CompareOptions& options);
/// `suspsim compare` (apps/suspsim/compare_command.cc; docs/baselines.md).
int Compare(const CompareOptions& options);

}  // namespace suspsim::cli
