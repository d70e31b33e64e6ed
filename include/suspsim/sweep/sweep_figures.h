#pragma once
/// @file sweep/sweep_figures.h
/// Figures of a study, drawn by gnuplot into OUT/figures: box plots per case of four metrics of
/// the first window (RMS heave and pitch acceleration, peak |RSD|, peak per-wheel RTF), the
/// distribution (histogram) of the RMS heave acceleration per case, and the time history of
/// each case's worst run (largest RMS heave acceleration), simulated again. Each figure is a
/// script NAME.gp next to its data, NAME.png and NAME.svg.

#include <filesystem>
#include <vector>

#include "suspsim/sweep/runs_csv.h"
#include "suspsim/sweep/study.h"

namespace suspsim::sweep {

/// Writes the data, the scripts and (via gnuplot) the images; returns the images written.
/// Throws std::runtime_error naming the figure when gnuplot fails. Call only when
/// GnuplotAvailable() (figures.h).
std::vector<std::filesystem::path> WriteSweepFigures(const std::filesystem::path& out_dir,
                                                     const Study& study, const RunsTable& table);

}  // namespace suspsim::sweep
