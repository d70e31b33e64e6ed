#pragma once
/// @file sweep/sweep_output.h
/// The output folder of a study: runs.csv appended run by run (flushed), study.toml and the
/// resolved base scenario.toml (to check a resumed study is the same study), and at the end
/// runs.csv sorted by run index, summary.md, summary.json (all written atomically) and figures.

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "suspsim/sweep/engine.h"
#include "suspsim/sweep/study.h"

namespace suspsim::sweep {

class SweepOutput {
 public:
  /// Creates `dir` and starts runs.csv. Without `resume` an existing runs.csv is an error
  /// (std::invalid_argument); with it the runs already complete are kept (torn rows dropped)
  /// and the folder must be this study's (std::invalid_argument otherwise). Throws
  /// std::runtime_error when a file cannot be written.
  SweepOutput(std::filesystem::path dir, const Study& study, bool resume);
  ~SweepOutput();
  SweepOutput(const SweepOutput&) = delete;
  SweepOutput& operator=(const SweepOutput&) = delete;

  /// Runs of the study not yet in runs.csv, in index order.
  const std::vector<long>& missing_runs() const noexcept { return missing_; }
  long done_before() const noexcept { return done_before_; }
  long dropped_rows() const noexcept { return dropped_rows_; }

  /// Appends the rows of a run (RunsCsvRows) and flushes. Throws std::runtime_error.
  void Append(std::string_view rows);

  /// Sorts runs.csv, writes summary.md and summary.json, when `figures` the figures and when
  /// `html` report.html (sweep_html.h). Returns notices for the user (e.g. figures skipped
  /// because gnuplot is missing). Throws std::runtime_error when a file cannot be written.
  /// The figures are the half car's: for the quarter and the full car they are skipped, with a
  /// notice.
  std::vector<std::string> Finish(bool figures, bool html = false);
  /// Whether Finish(true) draws the figures of this study's model (the half car's only).
  bool DrawsFigures() const noexcept;

  const std::filesystem::path& dir() const noexcept { return dir_; }

 private:
  std::filesystem::path dir_;
  const Study& study_;
  std::vector<long> missing_;
  long done_before_{0};
  long dropped_rows_{0};
  std::FILE* runs_{nullptr};
};

}  // namespace suspsim::sweep
