// Regression pins of the paper reproduction: every metric of every controller x fault case x
// window against tests/regression/golden/paper_metrics.csv, with Dormand-Prince (rtol 1e-9) and
// with RK4 at 1e-4 s; and byte-identical CSVs from two runs.
//
// The paper's results are to stay exactly as they are while the library grows around them, so
// the Dormand-Prince metrics are also pinned to the bit: paper_metrics_exact.csv holds them
// with 17 significant digits (every double round-trips), compared with ==. Any change of the
// arithmetic on the paper's path, even a reordered sum, fails it; the tolerance test above
// then says whether the change is numerical noise or a change of the model.
//
// Tolerance: |value - golden| <= 1e-4 |golden| + 1e-9 (SI units); durations (time with a wheel
// lifted off, time in saturation) within two 1 ms samples. The two integrators agree to
// about 7e-6 relative on every metric (measured), so 1e-4 separates integrator error from a
// change of the model or a law. Regenerate the golden file after an intended change with
//   SUSPSIM_UPDATE_GOLDEN=1 build/release/tests/suspsim_tests --gtest_filter=PaperRegression.*
// and say why in the commit.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/output.h"
#include "suspsim/report/paper.h"

namespace suspsim {
namespace {

const char* kGolden = SUSPSIM_SOURCE_DIR "/tests/regression/golden/paper_metrics.csv";
const char* kGoldenExact = SUSPSIM_SOURCE_DIR "/tests/regression/golden/paper_metrics_exact.csv";

std::string Key(const PaperCase& c, const WindowMetrics& m) {
  return std::string(ControllerName(c.controller)) + (c.fault ? ",on," : ",off,") + m.window.name;
}

std::string GoldenCsv(const std::vector<PaperCase>& cases, int digits) {
  std::ostringstream out;
  out << "controller,fault,window";
  for (const auto& [name, value] : MetricFields(WindowMetrics{})) out << ',' << name;
  out << '\n';
  out.precision(digits);
  for (const PaperCase& c : cases) {
    for (const WindowMetrics& m : c.report.windows) {
      out << Key(c, m);
      for (const auto& [name, value] : MetricFields(m)) out << ',' << value;
      out << '\n';
    }
  }
  return out.str();
}

std::map<std::string, std::vector<double>> ReadGolden(const char* path = kGolden) {
  std::map<std::string, std::vector<double>> rows;
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string controller, fault, window, cell;
    std::getline(ss, controller, ',');
    std::getline(ss, fault, ',');
    std::getline(ss, window, ',');
    std::vector<double> values;
    while (std::getline(ss, cell, ',')) values.push_back(std::stod(cell));
    rows[controller + "," + fault + "," + window] = values;
  }
  return rows;
}

void ExpectMatchesGolden(const std::vector<PaperCase>& cases, const char* label) {
  const auto golden = ReadGolden();
  ASSERT_EQ(golden.size(), 48u) << "12 cases x 4 windows";
  for (const PaperCase& c : cases) {
    ASSERT_TRUE(c.result.status.ok()) << c.result.status.message;
    for (const WindowMetrics& m : c.report.windows) {
      const auto it = golden.find(Key(c, m));
      ASSERT_NE(it, golden.end()) << Key(c, m);
      const auto fields = MetricFields(m);
      ASSERT_EQ(fields.size(), it->second.size());
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const double expected = it->second[i];
        // Durations (lift-off, saturation) count samples: allow two samples of 1 ms.
        const bool duration = fields[i].first.find("_time_") != std::string_view::npos;
        EXPECT_NEAR(fields[i].second, expected, duration ? 2e-3 : 1e-4 * std::abs(expected) + 1e-9)
            << label << ": " << Key(c, m) << " " << fields[i].first;
      }
    }
  }
}

TEST(PaperRegression, DormandPrinceMatchesGoldenMetrics) {
  const Scenario s = BuiltinScenario("paper");
  const std::vector<PaperCase> cases = RunPaperCases(s);
  if (std::getenv("SUSPSIM_UPDATE_GOLDEN") != nullptr) {
    std::ofstream(kGolden) << GoldenCsv(cases, 12);
    std::ofstream(kGoldenExact) << GoldenCsv(cases, 17);
    GTEST_SKIP() << "golden files rewritten";
  }
  ExpectMatchesGolden(cases, "dopri5 rtol 1e-9");

  const auto exact = ReadGolden(kGoldenExact);
  ASSERT_EQ(exact.size(), 48u) << "12 cases x 4 windows";
  int differing = 0;
  for (const PaperCase& c : cases) {
    for (const WindowMetrics& m : c.report.windows) {
      const auto it = exact.find(Key(c, m));
      ASSERT_NE(it, exact.end()) << Key(c, m);
      const auto fields = MetricFields(m);
      ASSERT_EQ(fields.size(), it->second.size());
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (fields[i].second == it->second[i]) continue;
        if (++differing <= 10) {  // the first few, with their relative change
          ADD_FAILURE() << "not the same bits: " << Key(c, m) << " " << fields[i].first << " = "
                        << std::setprecision(17) << fields[i].second << ", pinned " << it->second[i]
                        << " (relative " << (fields[i].second - it->second[i]) / it->second[i]
                        << ")";
        }
      }
    }
  }
  EXPECT_EQ(differing, 0) << "metrics differ from paper_metrics_exact.csv in their last bits";
}

TEST(PaperRegression, RungeKutta4AgreesWithinTheSameTolerance) {
  Scenario s = BuiltinScenario("paper");
  s.simulation.integrator = IntegratorKind::kRungeKutta4;
  s.simulation.fixed_step_s = 1e-4;
  ExpectMatchesGolden(RunPaperCases(s), "rk4 1e-4 s");
}

TEST(PaperRegression, TwoRunsGiveByteIdenticalCsv) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = ControllerKind::kAfppf;
  const SimulationResult a = Simulate(s);
  const SimulationResult b = Simulate(s);
  const std::string csv_a = TrajectoryCsv(a.trajectory, s.heave_envelope, s.pitch_envelope);
  const std::string csv_b = TrajectoryCsv(b.trajectory, s.heave_envelope, s.pitch_envelope);
  EXPECT_GT(csv_a.size(), 1000000u);
  EXPECT_TRUE(csv_a == csv_b);
}

}  // namespace
}  // namespace suspsim
