#pragma once
/// @file sweep/runs_csv.h
/// runs.csv: one row per run and case, with the run index, draw, controller, fault, status and
/// failure cause, every varied value under its dotted key, every metric of every window
/// ("METRIC@WINDOW", e.g. rms_zs_ddot_m_per_s2@0-15s) and the envelope exits. Numbers are
/// written in their shortest exact form, so a row reads back to the same values. Reading is
/// tolerant of a torn last line (a killed study) for --resume.

#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "suspsim/sweep/engine.h"
#include "suspsim/sweep/study.h"

namespace suspsim::sweep {

/// Columns of the envelope check, after the metrics.
inline constexpr std::string_view kEnvelopeColumns[] = {
    "envelope_exits", "envelope_exit_heave_s", "envelope_exit_pitch_s", "envelope_worst_ratio"};

/// Column names in order.
std::vector<std::string> RunsCsvColumns(const Study& study);

/// The header line (with '\n').
std::string RunsCsvHeader(const Study& study);

/// The rows of one run (one line per case, each with '\n').
std::string RunsCsvRows(const Study& study, const RunResult& result);

/// One field, quoted as RFC 4180 says when it holds a comma, a quote or a line break.
std::string CsvField(std::string_view text);

/// A parsed runs.csv.
struct RunsTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  ///< complete rows only, each columns.size() long
  /// Column index by name; throws std::out_of_range naming the column when there is none.
  std::size_t Column(std::string_view name) const;
  bool HasColumn(std::string_view name) const;
};

/// Parses CSV text. A last line without its '\n', or a row with the wrong number of fields,
/// is dropped (and counted in `dropped` when given).
RunsTable ParseRunsCsv(std::string_view text, long* dropped = nullptr);

/// What a resumed study keeps of an existing runs.csv: the runs all of whose cases are there.
struct ResumeState {
  std::set<long> done_runs;
  std::string kept_text;  ///< header + the rows of done_runs, in their file order
  long dropped_rows{0};   ///< torn lines and rows of incomplete runs
};

/// Throws std::runtime_error when the header is not the study's (another study's file).
ResumeState ReadForResume(const Study& study, std::string_view runs_csv_text);

/// Header + rows sorted by run index (stable: the cases keep their order). The final
/// runs.csv of a study, identical whatever the threads, ranks or interruptions.
std::string SortRunsCsv(std::string_view runs_csv_text);

}  // namespace suspsim::sweep
