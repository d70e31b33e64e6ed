/// @file sweep/sweep_output.cc
/// The output folder of a study: starting or resuming runs.csv, appending, and the final files.

#include "suspsim/sweep/sweep_output.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "suspsim/io/output.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/report/figures.h"
#include "suspsim/sweep/runs_csv.h"
#include "suspsim/sweep/summary.h"
#include "suspsim/sweep/sweep_figures.h"
#include "suspsim/sweep/sweep_html.h"

namespace suspsim::sweep {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error(
        fmt::format("cannot read {}: {}", path.string(), std::strerror(errno)));
  std::ostringstream text;
  text << in.rdbuf();
  return std::move(text).str();
}

}  // namespace

SweepOutput::SweepOutput(fs::path dir, const Study& study, bool resume)
    : dir_(std::move(dir)), study_(study) {
  const fs::path runs = dir_ / "runs.csv";
  std::error_code ec;
  const bool exists = fs::exists(runs, ec);
  if (exists && !resume) {
    throw std::invalid_argument(fmt::format(
        "{} exists; allowed: --resume to continue that study, or another --out", runs.string()));
  }
  try {
    fs::create_directories(dir_);
  } catch (const fs::filesystem_error& e) {
    throw std::runtime_error(
        fmt::format("cannot create {}: {}", dir_.string(), e.code().message()));
  }
  const std::string scenario_toml = SaveScenarioToString(study_.base);
  std::set<long> done;
  if (exists) {
    // The same study: the same study file and base scenario (the number of draws may differ:
    // run i's values do not depend on it).
    const fs::path study_copy = dir_ / "study.toml";
    const fs::path scenario_copy = dir_ / "scenario.toml";
    if (!fs::exists(study_copy, ec) || ReadFile(study_copy) != study_.text ||
        !fs::exists(scenario_copy, ec) || ReadFile(scenario_copy) != scenario_toml) {
      throw std::invalid_argument(fmt::format(
          "--resume: {} was written by another study (its study.toml or scenario.toml differs); "
          "allowed: resume with the same study file and base scenario, or another --out",
          dir_.string()));
    }
    const ResumeState state = ReadForResume(study_, ReadFile(runs));
    WriteFileAtomically(runs, state.kept_text);  // without torn rows and incomplete runs
    done = state.done_runs;
    dropped_rows_ = state.dropped_rows;
  } else {
    WriteFileAtomically(dir_ / "study.toml", study_.text);
    WriteFileAtomically(dir_ / "scenario.toml", scenario_toml);
    WriteFileAtomically(runs, RunsCsvHeader(study_));
  }
  for (long i = 0; i < study_.NumRuns(); ++i) {
    if (done.contains(i)) {
      ++done_before_;
    } else {
      missing_.push_back(i);
    }
  }
  runs_ = std::fopen(runs.c_str(), "ab");
  if (runs_ == nullptr) {
    throw std::runtime_error(
        fmt::format("cannot open {} for appending: {}", runs.string(), std::strerror(errno)));
  }
}

SweepOutput::~SweepOutput() {
  if (runs_ != nullptr) std::fclose(runs_);
}

void SweepOutput::Append(std::string_view rows) {
  if (runs_ == nullptr) throw std::logic_error("SweepOutput::Append after Finish");
  if (std::fwrite(rows.data(), 1, rows.size(), runs_) != rows.size() || std::fflush(runs_) != 0) {
    throw std::runtime_error(
        fmt::format("cannot append to {}: {}", (dir_ / "runs.csv").string(), std::strerror(errno)));
  }
}

bool SweepOutput::DrawsFigures() const noexcept {
  return study_.base.model == VehicleModelKind::kHalf;
}

std::vector<std::string> SweepOutput::Finish(bool figures, bool html) {
  std::vector<std::string> notices;
  if (runs_ != nullptr) {
    const bool closed = std::fclose(runs_) == 0;
    runs_ = nullptr;
    if (!closed)
      throw std::runtime_error(fmt::format("cannot write {}", (dir_ / "runs.csv").string()));
  }
  const fs::path runs = dir_ / "runs.csv";
  const std::string sorted = SortRunsCsv(ReadFile(runs));
  WriteFileAtomically(runs, sorted);
  const RunsTable table = ParseRunsCsv(sorted);
  const std::vector<CaseSummary> cases = SummarizeRuns(table);
  WriteFileAtomically(dir_ / "summary.json", SweepSummaryJson(study_, cases));
  WriteFileAtomically(dir_ / "summary.md", SweepSummaryMarkdown(study_, cases));
  if (html) {
    WriteHtmlReport(dir_ / "report.html",
                    SweepHtmlReport(study_, table, cases, ReadFile(dir_ / "scenario.toml")));
  }
  if (figures && !DrawsFigures()) {
    // the figures are of the half car's metrics (rms_zs_ddot_m_per_s2, peak_abs_rsd_front, ...)
    notices.push_back(fmt::format(
        "figures skipped: the sweep figures are drawn for the half car only; this study's "
        "scenario has plant.model = \"{}\" (runs.csv and the summaries have its metrics)",
        ModelName(study_.base.model)));
  } else if (figures) {
    if (!GnuplotAvailable()) {
      notices.emplace_back(
          "figures skipped: no gnuplot with the pngcairo and svg terminals on PATH");
    } else {
      try {
        WriteSweepFigures(dir_, study_, table);
      } catch (const std::exception& e) {
        notices.push_back(fmt::format("figures failed: {}", e.what()));
      }
    }
  }
  return notices;
}

}  // namespace suspsim::sweep
