#pragma once
/// @file frontier_tables.h
/// `suspsim compare --frontier`: the LQ trade-off curves of lq_frontier.h on ISO 8608 class C at
/// 20 m/s and the built-in linear laws placed against them (exactly, by their gains), as
/// frontier.csv, frontier_points.csv and frontier.md.

#include <string>
#include <vector>

#include "suspsim/control/controller_config.h"
#include "suspsim/control/lq_frontier.h"
#include "suspsim/scenario/scenario.h"

namespace suspsim {

/// A law against both curves.
struct FrontierPlacement {
  std::string controller;
  /// "exact": a linear law, by its gain on the linear model; "simulated": a nonlinear one, by a
  /// run (SimulatedPlacement); "stopped: CAUSE" when that run did not reach its end.
  std::string placed_by{"exact"};
  PlacedPoint deflection;   ///< on the deflection axis
  PlacedPoint tire_load;    ///< on the tire-load axis
  double ratio_deflection;  ///< its RMS acceleration over the curve's at its deflection
  double ratio_tire_load;
  double slack_deflection;  ///< WorstFrontierSlack: >= 0 for every linear state feedback
  double slack_tire_load;   ///< (NaN for a simulated placement)
};

struct FrontierReport {
  double road_velocity_intensity_m2_per_s{};
  std::vector<FrontierPoint> deflection;
  std::vector<FrontierPoint> tire_load;
  std::vector<FrontierPlacement> laws;  ///< passive, skyhook, groundhook, hybrid, lqr
};

/// The curves (`points` designs per axis) and the linear built-ins with the gains of `gains`
/// (their tables), on the nominal car, for the road-velocity intensity W.
FrontierReport MakeFrontierReport(const HalfCarParams& nominal, const ControllerConfig& gains,
                                  double road_velocity_intensity_m2_per_s, int points);

/// Places a controller by simulation: 120 s of `iso` (an ISO 8608 scenario) with the nominal car
/// as the true one, constant arms, no fault and the road's band widened down to 0.002 cycle/m
/// (the curves assume white road velocity at every frequency), RMS over 10-120 s. The road's
/// rear wheel follows the front one, so the axles are correlated, unlike the curves' road: for
/// the LQ law the two differ by 3 % (docs/baselines.md); the placement is indicative.
FrontierPlacement SimulatedPlacement(const Scenario& iso, ControllerKind kind,
                                     const FrontierReport& curves);

/// axis,rho,rms_heave_accel_m_per_s2,rms_axis (m for deflection, N for tire_load)
std::string FrontierCsv(const FrontierReport& report);
/// One row per law: both placements, ratios and slacks.
std::string FrontierPointsCsv(const FrontierReport& report);
std::string FrontierMarkdown(const FrontierReport& report);
/// frontier.gp: a gnuplot script that draws frontier.png from the two CSVs next to it (run it in
/// that folder: gnuplot frontier.gp).
std::string FrontierGnuplotScript();

}  // namespace suspsim
