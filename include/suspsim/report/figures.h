#pragma once
/// @file figures.h
/// The paper's figures 3-11 (section 4.2) as gnuplot scripts and images, drawn from the per-run
/// trajectory CSVs that `suspsim paper` writes. Each figure is one script OUT/figures/figNN.gp
/// that reads the CSVs by column name (paths relative to OUT/figures, so a user can edit and
/// rerun it there with `gnuplot figNN.gp`) and writes figNN.png and figNN.svg. What the scripts
/// need to know beforehand (time range, thinning, which controllers a zoom row leaves out) is
/// computed from the same runs in memory, so the CSVs are not read back.
///
/// Layout: the left column is the fault-free case (a), the right column the case with the
/// actuator fault (b), whose fault window is shaded. Below the full-scale row of each quantity is a
/// zoom row over the steady state (zoom_start_s to the end) with its own y range; it leaves out the
/// passive suspension and every controller whose steady-state RMS exceeds 0.3 times the passive
/// one (their names are given in the panel title), so that the well-regulated responses are
/// readable (if every controller is that large, all are drawn). Figure 7 has rows for the front
/// and rear RSD, figure 8 for RTF eq. (13) (with zoom) and the front and rear wheel (full scale
/// only); these two are 1600 x 1450 px, the others 1600 x 1000.
/// Figure 11 (adaptive-weight norms) has one row per adaptive controller, columns
/// ||theta_v|| and ||theta_psi||, and both fault cases in every panel (the fault run with
/// markers). Every controller keeps its colour and dash pattern in every figure.

#include <filesystem>
#include <string>
#include <vector>

#include "suspsim/control/prescribed_performance.h"
#include "suspsim/simulation/trajectory.h"

namespace suspsim {

/// One run to draw: its trajectory in memory and the CSV the scripts read, which must be
/// TrajectoryCsv(*trajectory, heave_envelope, pitch_envelope) (output.h).
struct FigureRun {
  std::string controller;     ///< passive | backstepping | back-ppf | afppf-printed | afppf | other
  bool fault{false};          ///< true: the run with the actuator fault (panels (b))
  std::filesystem::path csv;  ///< absolute, or relative to the current directory
  const Trajectory* trajectory{nullptr};  ///< not owned; must outlive the call
  PerformanceEnvelope heave_envelope;     ///< the envelopes of the CSV's bound columns
  PerformanceEnvelope pitch_envelope;
};

struct FigureOptions {
  double fault_start_s{5.0}, fault_end_s{10.0};  ///< fault window, shaded on fault panels (s)
  double zoom_start_s{2.0};                      ///< start of the steady-state zoom rows (s)
  bool png{true}, svg{true};                     ///< which images to render
};

/// Writes OUT/figures/figNN.gp scripts and runs gnuplot on them, producing figNN.png and figNN.svg
/// for the paper's figures 3..11 (at most two gnuplot processes at a time); returns the images
/// written, figure by figure, PNG before SVG. Figure 11 is left out when no run has the signals
/// theta_v_norm and theta_psi_norm. Images are renamed into place only when gnuplot succeeds.
/// Throws std::invalid_argument when a run has no trajectory, std::runtime_error naming the CSV
/// when a run has no samples or its CSV does not exist, and naming the figure with gnuplot's
/// stderr when gnuplot fails.
std::vector<std::filesystem::path> WritePaperFigures(const std::filesystem::path& out_dir,
                                                     const std::vector<FigureRun>& runs,
                                                     const FigureOptions& options);

/// True when a usable gnuplot with the pngcairo and svg terminals is on PATH.
bool GnuplotAvailable();

}  // namespace suspsim
