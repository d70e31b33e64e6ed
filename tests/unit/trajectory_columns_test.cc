// The trajectory CSV (trajectory_columns.h, output.h) read back by column name: every named
// column must carry its own quantity. Checked by relations between columns that hold for any
// run (eqs. 2 and 42 of the force allocation, the RTF definitions), not by stored values.

#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/output.h"

#include <cmath>
#include <cstddef>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "suspsim/scenario/scenario.h"
#include "suspsim/vehicle/half_car.h"

namespace suspsim {
namespace {

/// The CSV as columns by name.
std::map<std::string, std::vector<double>> ReadColumns(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  {
    std::istringstream header(line);
    for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  }
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::size_t i = 0;
    for (std::string cell; std::getline(row, cell, ','); ++i) {
      if (i < names.size()) columns[names[i]].push_back(std::stod(cell));
    }
    EXPECT_EQ(i, names.size()) << "a row with another number of cells than the header";
  }
  return columns;
}

/// 10 significant digits in the file: agreement to 1e-8 of the larger magnitude involved.
void ExpectNear(double a, double b, double scale, const std::string& what, std::size_t row) {
  EXPECT_NEAR(a, b, 1e-8 * std::max({1.0, std::abs(a), std::abs(b), scale}))
      << what << " at row " << row;
}

// Back-PPF on the paper's road without faults: no saturation, no actuator lag, so the wheel
// commands are eq. (42)'s split of the virtual command with the controller's (nominal) c and d,
// and the forces on the body recombine the wheel forces by eq. (2) with the true c and d.
TEST(TrajectoryColumnsTest, ForceColumnsSatisfyTheAllocationEquations) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = ControllerKind::kBacksteppingPpf;
  s.faults = FaultSchedule{};
  s.simulation.duration_s = 0.3;
  s.truth.cg_to_front_axle_m = 1.1;  // geometry of the true plant unlike the nominal one
  s.truth.cg_to_rear_axle_m = 1.6;
  const SimulationResult result = Simulate(s);
  ASSERT_TRUE(result.status.ok()) << result.status.message;
  auto col = ReadColumns(TrajectoryCsv(result.trajectory, s.heave_envelope, s.pitch_envelope));
  const std::size_t n = col["t_s"].size();
  ASSERT_GT(n, 100U);
  const double c = s.nominal.cg_to_front_axle_m, d = s.nominal.cg_to_rear_axle_m;
  const double tc = s.truth.cg_to_front_axle_m, td = s.truth.cg_to_rear_axle_m;
  double largest_moment = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double f_cmd = col["Fuf_cmd_N"][i], r_cmd = col["Fur_cmd_N"][i];
    const double fv_cmd = col["Fv_cmd_N"][i], fpsi_cmd = col["Fpsi_cmd_Nm"][i];
    ExpectNear(f_cmd + r_cmd, fv_cmd, std::abs(f_cmd) + std::abs(r_cmd), "Fuf_cmd + Fur_cmd", i);
    ExpectNear(d * r_cmd - c * f_cmd, fpsi_cmd, d * std::abs(r_cmd) + c * std::abs(f_cmd),
               "d Fur_cmd - c Fuf_cmd", i);
    // without faults and limits the wheels deliver their commands
    ExpectNear(col["Fuf_N"][i], f_cmd, 0.0, "Fuf_N", i);
    ExpectNear(col["Fur_N"][i], r_cmd, 0.0, "Fur_N", i);
    const double front = col["Fuf_N"][i], rear = col["Fur_N"][i];
    ExpectNear(front + rear, col["Fv_N"][i], std::abs(front) + std::abs(rear), "Fv_N", i);
    ExpectNear(td * rear - tc * front, col["Fpsi_Nm"][i],
               td * std::abs(rear) + tc * std::abs(front), "Fpsi_Nm", i);
    largest_moment = std::max(largest_moment, std::abs(fpsi_cmd));
  }
  EXPECT_GT(largest_moment, 100.0) << "the pitch channel must be exercised for this to test c, d";
}

// rtf_f, rtf_r: the tire forces over the static wheel loads (errata E7), front and rear apart
// (they differ: c != d); rtf: their sum over the total weight (eq. 13); rsd: deflection over
// the stroke limit (eq. 12).
TEST(TrajectoryColumnsTest, RatioColumnsAreTheirDefinitions) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = ControllerKind::kPassive;
  s.simulation.duration_s = 0.3;
  const SimulationResult result = Simulate(s);
  ASSERT_TRUE(result.status.ok()) << result.status.message;
  auto col = ReadColumns(TrajectoryCsv(result.trajectory, s.heave_envelope, s.pitch_envelope));
  const HalfCarParams& p = s.truth;
  const double wb = p.cg_to_front_axle_m + p.cg_to_rear_axle_m;
  const double g = p.gravity_m_per_s2;
  const double static_front =
      (p.sprung_mass_kg * p.cg_to_rear_axle_m / wb + p.unsprung_mass_front_kg) * g;
  const double static_rear =
      (p.sprung_mass_kg * p.cg_to_front_axle_m / wb + p.unsprung_mass_rear_kg) * g;
  const double weight = (p.sprung_mass_kg + p.unsprung_mass_front_kg + p.unsprung_mass_rear_kg) * g;
  ASSERT_GT(std::abs(static_front - static_rear), 100.0);
  for (std::size_t i = 0; i < col["t_s"].size(); ++i) {
    const double tf = col["tire_f_N"][i], tr = col["tire_r_N"][i];
    ExpectNear(col["rtf_f"][i], tf / static_front, 0.0, "rtf_f", i);
    ExpectNear(col["rtf_r"][i], tr / static_rear, 0.0, "rtf_r", i);
    ExpectNear(col["rtf"][i], (tf + tr) / weight, 0.0, "rtf", i);
    ExpectNear(col["rsd_f"][i], col["defl_f_m"][i] / p.stroke_limit_m, 0.0, "rsd_f", i);
    ExpectNear(col["rsd_r"][i], col["defl_r_m"][i] / p.stroke_limit_m, 0.0, "rsd_r", i);
  }
}

}  // namespace
}  // namespace suspsim
