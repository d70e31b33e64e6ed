#include "suspsim/report/frontier_tables.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "suspsim/io/run_case.h"

namespace suspsim {

FrontierReport MakeFrontierReport(const HalfCarParams& nominal, const ControllerConfig& gains,
                                  double road_velocity_intensity_m2_per_s, int points) {
  const double w = road_velocity_intensity_m2_per_s;
  FrontierReport report;
  report.road_velocity_intensity_m2_per_s = w;
  report.deflection = TraceLqFrontier(nominal, FrontierAxis::kDeflection, w, points);
  report.tire_load = TraceLqFrontier(nominal, FrontierAxis::kTireLoad, w, points);
  const std::vector<std::pair<std::string, LqrGain>> laws{
      {"passive", LqrGain::Zero()},
      {"skyhook", HookGain(CoefficientsOf(gains.skyhook), nominal)},
      {"groundhook", HookGain(CoefficientsOf(gains.groundhook), nominal)},
      {"hybrid", HookGain(CoefficientsOf(gains.hybrid), nominal)},
      {"lqr", DesignLqr(nominal, gains.lqr).k},
  };
  for (const auto& [name, k] : laws) {
    FrontierPlacement p{name,
                        "exact",
                        PlaceGain(nominal, k, FrontierAxis::kDeflection, w),
                        PlaceGain(nominal, k, FrontierAxis::kTireLoad, w),
                        0,
                        0,
                        0,
                        0};
    p.ratio_deflection = AccelerationAboveFrontier(report.deflection, p.deflection);
    p.ratio_tire_load = AccelerationAboveFrontier(report.tire_load, p.tire_load);
    p.slack_deflection = WorstFrontierSlack(report.deflection, p.deflection);
    p.slack_tire_load = WorstFrontierSlack(report.tire_load, p.tire_load);
    report.laws.push_back(p);
  }
  return report;
}

FrontierPlacement SimulatedPlacement(const Scenario& iso, ControllerKind kind,
                                     const FrontierReport& curves) {
  Scenario s = iso;
  s.controller.kind = kind;
  s.truth = s.nominal;
  s.arms = MomentArms::kConstant;
  s.faults = {};
  s.simulation.duration_s = 120.0;
  s.simulation.log_period_s = 0.005;
  auto& road = std::get<Iso8608Spec>(s.road);
  road.length_m = road.speed_m_per_s * s.simulation.duration_s + road.wheelbase_m + 10.0;
  road.n_min_cycle_per_m = 0.002;
  road.num_components = 4000;
  s.metric_windows = {TimeWindow{"10-120s", 10.0, 120.0}};
  CaseOptions keep;
  keep.keep_trajectory = true;
  const CaseRun run = RunCase(s, keep);
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  FrontierPlacement p{
      std::string(ControllerName(kind)), "simulated", {}, {}, kNaN, kNaN, kNaN, kNaN};
  if (!run.status.ok()) {
    p.placed_by = "stopped: " + run.status.message;
    return p;
  }
  const double c = s.nominal.cg_to_front_axle_m;
  const double d = s.nominal.cg_to_rear_axle_m;
  double acc2 = 0.0, defl2 = 0.0, tire2 = 0.0;
  long n = 0;
  for (const Sample& x : run.trajectory.samples) {
    if (x.t_s < 10.0) continue;
    const double df = x.x[kZs] - c * x.x[kPitch] - x.x[kZuf];
    const double dr = x.x[kZs] + d * x.x[kPitch] - x.x[kZur];
    const double tf = s.nominal.tire_stiffness_front_N_per_m * (x.x[kZuf] - x.road.z_front_m);
    const double tr = s.nominal.tire_stiffness_rear_N_per_m * (x.x[kZur] - x.road.z_rear_m);
    acc2 += x.zs_ddot_m_per_s2 * x.zs_ddot_m_per_s2;
    defl2 += 0.5 * (df * df + dr * dr);
    tire2 += 0.5 * (tf * tf + tr * tr);
    ++n;
  }
  const double dn = static_cast<double>(std::max(1L, n));
  p.deflection = {std::sqrt(acc2 / dn), std::sqrt(defl2 / dn), 0.0};
  p.tire_load = {std::sqrt(acc2 / dn), std::sqrt(tire2 / dn), 0.0};
  p.ratio_deflection = AccelerationAboveFrontier(curves.deflection, p.deflection);
  p.ratio_tire_load = AccelerationAboveFrontier(curves.tire_load, p.tire_load);
  return p;
}

std::string FrontierCsv(const FrontierReport& report) {
  std::string out = "axis,rho,rms_heave_accel_m_per_s2,rms_axis\n";
  for (const FrontierPoint& p : report.deflection) {
    out += fmt::format("deflection,{},{},{}\n", p.rho, p.rms_heave_accel_m_per_s2, p.rms_axis);
  }
  for (const FrontierPoint& p : report.tire_load) {
    out += fmt::format("tire_load,{},{},{}\n", p.rho, p.rms_heave_accel_m_per_s2, p.rms_axis);
  }
  return out;
}

std::string FrontierPointsCsv(const FrontierReport& report) {
  std::string out =
      "controller,rms_heave_accel_m_per_s2,rms_deflection_m,ratio_deflection,slack_deflection,"
      "rms_tire_load_N,ratio_tire_load,slack_tire_load,placed_by\n";
  for (const FrontierPlacement& p : report.laws) {
    // the cause of a stopped run may hold commas: quoted as CSV says
    std::string by = p.placed_by;
    if (by.find_first_of(",\"") != std::string::npos) {
      std::string quoted = "\"";
      for (char ch : by) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
      by = quoted + "\"";
    }
    out += fmt::format("{},{},{},{},{},{},{},{},{}\n", p.controller,
                       p.deflection.rms_heave_accel_m_per_s2, p.deflection.rms_axis,
                       p.ratio_deflection, p.slack_deflection, p.tire_load.rms_axis,
                       p.ratio_tire_load, p.slack_tire_load, by);
  }
  return out;
}

std::string FrontierMarkdown(const FrontierReport& report) {
  std::string out = fmt::format(
      "# The LQ frontier\n\nWhite road velocity of intensity W = {:.5g} m^2/s under each tire, "
      "front and rear uncorrelated; the nominal car. Ratio: the law's RMS heave acceleration "
      "over the curve's at the law's deflection (or tire load); slack: the least relative "
      "excess of the law's LQ cost over the optimum on the curve's weights (>= 0: not below "
      "the curve).\n\n| controller | RMS heave acc, m/s^2 | RMS deflection, mm | ratio | slack | "
      "RMS tire load, N | ratio | slack | placed by "
      "|\n|---|---:|---:|---:|---:|---:|---:|---:|---|\n",
      report.road_velocity_intensity_m2_per_s);
  for (const FrontierPlacement& p : report.laws) {
    out +=
        fmt::format("| {} | {:.4g} | {:.4g} | {:.3g} | {:.3g} | {:.4g} | {:.3g} | {:.3g} | {} |\n",
                    p.controller, p.deflection.rms_heave_accel_m_per_s2,
                    1e3 * p.deflection.rms_axis, p.ratio_deflection, p.slack_deflection,
                    p.tire_load.rms_axis, p.ratio_tire_load, p.slack_tire_load, p.placed_by);
  }
  out += "\nThe curves: frontier.csv.\n";
  return out;
}

std::string FrontierGnuplotScript() {
  return R"(# Written by suspsim compare --frontier. Run it in this folder: gnuplot frontier.gp
set datafile separator ','
set datafile columnheaders
set terminal pngcairo size 1500,620 font ',11'
set output 'frontier.png'
set multiplot layout 1,2 title 'LQ frontier, ISO 8608 class C at 20 m/s (uncorrelated axles), and the linear laws'
set logscale xy
set grid
set yrange [1e-3:10]
set ylabel 'RMS heave acceleration, m/s^2'
set xlabel 'RMS suspension deflection, mm'
plot 'frontier.csv' using (strcol(1) eq 'deflection' ? 1e3 * $4 : NaN):3 with lines lw 2 title 'LQ frontier',      'frontier_points.csv' using (1e3 * $3):2 with points pt 7 ps 1.5 notitle,      '' using (1e3 * $3):2:1 with labels offset char 1,1 notitle
set xlabel 'RMS dynamic tire load (tire spring), N'
unset logscale x
set xrange [500:1250]
plot 'frontier.csv' using (strcol(1) eq 'tire_load' ? $4 : NaN):3 with lines lw 2 title 'LQ frontier',      'frontier_points.csv' using 6:2 with points pt 7 ps 1.5 notitle,      '' using 6:2:1 with labels offset char 1,1 notitle
unset multiplot
)";
}

}  // namespace suspsim
