#pragma once
/// @file paper.h
/// The reproduction of the seed paper: every controller with the fault off and on, on the
/// built-in `paper` scenario, and the comparison tables the paper's claims are judged by.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "suspsim/io/output.h"
#include "suspsim/scenario/scenario.h"

namespace suspsim {

/// The paper's headline number: "the RMS acceleration value ... is decreased by 68.1 %".
inline constexpr double kPaperClaimedReductionPercent = 68.1;

struct PaperCase {
  ControllerKind controller{};
  bool fault{false};
  SimulationResult result;
  RunReport report;
};

/// Called after each finished case with (index, total, the case).
using PaperProgress = std::function<void(int, int, const PaperCase&)>;

/// Runs every controller of the catalogue with the scenario's faults removed and kept.
std::vector<PaperCase> RunPaperCases(const Scenario& scenario, const PaperProgress& progress = {});

/// The case of `kind` with or without the fault; nullptr when `cases` has none.
const PaperCase* FindPaperCase(const std::vector<PaperCase>& cases, ControllerKind kind,
                               bool fault);

/// Percent reductions of RMS heave and pitch acceleration of `value` against `reference`.
struct Reduction {
  double heave_percent{};
  double pitch_percent{};
};
Reduction AccelerationReduction(const WindowMetrics& value, const WindowMetrics& reference);

/// The per-run trajectory files `suspsim paper` writes, which summary.json names (run_csv,
/// run_hdf5).
struct PaperRunFiles {
  bool csv{true};    ///< runs/STEM.csv
  bool hdf5{false};  ///< runs/STEM.h5 (hdf5_trajectory.h)
};

/// Tables of every metric for every controller x fault case x window, with the reductions
/// against back-ppf and passive and the envelope exits.
std::string PaperSummaryCsv(const std::vector<PaperCase>& cases);
std::string PaperSummaryMarkdown(const std::vector<PaperCase>& cases, const Scenario& scenario);
std::string PaperSummaryJson(const std::vector<PaperCase>& cases, const Scenario& scenario,
                             PaperRunFiles files = {});

/// File stem of a case, e.g. "back-ppf_fault-on".
std::string PaperCaseStem(const PaperCase& c);

/// The format of the per-run trajectory files.
enum class TrajectoryFormat { kCsv, kHdf5 };

struct PaperOutputOptions {
  bool figures{true};  ///< draw figures 3-11 (figures.h) after the data files
  /// kHdf5: runs/STEM.h5 for every case, and runs/STEM.csv only with `figures` (the figures'
  /// gnuplot scripts read the CSVs).
  TrajectoryFormat trajectories{TrajectoryFormat::kCsv};
  /// Called once the data files are written, before the figures are drawn (only when `figures`
  /// is set); returning false skips the figures (e.g. when gnuplot is missing).
  std::function<bool()> before_figures;
};

/// Writes the files of `suspsim paper` into `out` (created as needed), each atomically
/// (WriteFileAtomically): runs/STEM.csv (or .h5, options.trajectories) for every case,
/// scenario.toml, summary.csv, summary.md,
/// summary.json and, with options.figures, figures/ (WritePaperFigures; the fault window shaded
/// is the scenario's first heave fault, if any). Returns the images written (none without
/// figures). Throws what WriteFileAtomically, WriteTrajectoryHdf5 and WritePaperFigures throw.
std::vector<std::filesystem::path> WritePaperOutputs(const std::filesystem::path& out,
                                                     const std::vector<PaperCase>& cases,
                                                     const Scenario& scenario,
                                                     const PaperOutputOptions& options = {});

}  // namespace suspsim
