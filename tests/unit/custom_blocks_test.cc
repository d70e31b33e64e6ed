// A closed loop of one's own from the library's blocks, without touching a library file: a 1-DOF
// mass-spring plant (m x'' = -k x + u) and a proportional-derivative controller
// (u = -Kp x - Kd x'), simulated by the library's loop with its window-metric consumer and its
// streaming CSV writer. The closed loop m x'' + Kd x' + (k + Kp) x = 0 from x(0) = x0, x'(0) = 0
// has the solution
//   x(t) = x0 exp(-zeta wn t) (cos(wd t) + zeta wn / wd sin(wd t)),
//   v(t) = -x0 (wn^2 / wd) exp(-zeta wn t) sin(wd t),
// wn = sqrt((k + Kp) / m), zeta = Kd / (2 sqrt((k + Kp) m)), wd = wn sqrt(1 - zeta^2),
// which every output must reproduce to 1e-9.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

#include "suspsim/analysis/window_stats.h"
#include "suspsim/base/blocks.h"
#include "suspsim/simulation/closed_loop.h"
#include "suspsim/simulation/csv_writer.h"
#include "suspsim/simulation/simulation_config.h"

namespace {

using State2 = std::array<double, 2>;  // x (m), x' (m/s)

/// The plant: a mass on a spring, no road.
struct MassSpring {
  using State = State2;
  struct Road {};
  using Forces = double;  // N, on the mass
  struct Sample {
    double t_s{};
    double x_m{};
    double v_m_per_s{};
    double a_m_per_s2{};
    double force_N{};
  };

  double mass_kg;
  double stiffness_N_per_m;

  Road RoadAt(double) const noexcept { return {}; }
  State Derivatives(const State& x, const Road&, const double& u) const noexcept {
    return {x[1], (-stiffness_N_per_m * x[0] + u) / mass_kg};
  }
  std::vector<double> Breakpoints(double) const { return {}; }
  template <class Parts>
  Sample MakeSample(const Parts& p) const noexcept {
    return {p.t_s, p.x[0], p.x[1], p.x_dot[1], p.delivered.forces};
  }
};

bool IsFinite(const MassSpring::Sample& s) noexcept {
  return std::isfinite(s.x_m) && std::isfinite(s.v_m_per_s) && std::isfinite(s.force_N);
}

/// The controller: proportional-derivative on the exact state, no state of its own.
struct ProportionalDerivative {
  using State = std::array<double, 0>;
  using Measurement = suspsim::StateMeasurement<State2>;
  double kp_N_per_m;
  double kd_Ns_per_m;
  State InitialState() const noexcept { return {}; }
  double Compute(const Measurement& y, const State&, State&) const noexcept {
    return -kp_N_per_m * y.x[0] - kd_Ns_per_m * y.x[1];
  }
  std::span<const std::string_view> SignalNames() const noexcept { return {}; }
  std::span<const std::string_view> StateNames() const noexcept { return {}; }
};

/// The allocation: the controller's force is the actuator's command.
struct Direct {
  double Allocate(const double& u) const noexcept { return u; }
};

/// An ideal actuator: delivers its command, no state, no faults.
struct IdealActuator {
  using Command = double;
  using State = std::array<double, 0>;
  struct Regime {};
  struct Delivered {
    double forces;
  };
  State InitialState() const noexcept { return {}; }
  Regime RegimeAt(double) const noexcept { return {}; }
  Delivered Deliver(const double& u, const Regime&, const State&, State&) const noexcept {
    return {u};
  }
  std::vector<double> Breakpoints(double) const { return {}; }
};

static_assert(suspsim::PlantModel<MassSpring>);
static_assert(suspsim::Controller<ProportionalDerivative>);
static_assert(suspsim::Actuation<IdealActuator>);
static_assert(suspsim::ForceAllocation<Direct, double, double>);

/// The CSV columns of the sample: one declaration, as the library's writer expects.
struct MassSpringColumns {
  void Begin(const suspsim::StreamInfo&) {}
  template <class V>
  void Visit(const MassSpring::Sample& s, V&& v) const {
    v("t_s", s.t_s);
    v("x_m", s.x_m);
    v("v_m_per_s", s.v_m_per_s);
    v("a_m_per_s2", s.a_m_per_s2);
    v("force_N", s.force_N);
  }
};

/// Several consumers, in order.
struct Both {
  suspsim::WindowStats<MassSpring::Sample>& stats;
  suspsim::CsvWriter<MassSpring::Sample, MassSpringColumns>& csv;
  std::vector<MassSpring::Sample>& kept;
  void Begin(const suspsim::StreamInfo& info) {
    stats.Begin(info);
    csv.Begin(info);
  }
  void Consume(const MassSpring::Sample& s) {
    stats.Consume(s);
    csv.Consume(s);
    kept.push_back(s);
  }
};

struct Exact {
  double x0, wn, zeta, wd;
  double X(double t) const {
    return x0 * std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
  }
  double V(double t) const {
    return -x0 * wn * wn / wd * std::exp(-zeta * wn * t) * std::sin(wd * t);
  }
};

std::vector<std::vector<double>> ReadCsv(const std::filesystem::path& path, std::string* header) {
  std::ifstream in(path);
  std::getline(in, *header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST(CustomBlocksTest, MassSpringWithPdMatchesTheAnalyticSolution) {
  const MassSpring plant{2.0, 50.0};
  const ProportionalDerivative pd{30.0, 4.0};
  const double x0 = 0.05;
  const double k_total = plant.stiffness_N_per_m + pd.kp_N_per_m;
  const double wn = std::sqrt(k_total / plant.mass_kg);
  const double zeta = pd.kd_Ns_per_m / (2.0 * std::sqrt(k_total * plant.mass_kg));
  const Exact exact{x0, wn, zeta, wn * std::sqrt(1.0 - zeta * zeta)};

  suspsim::SimulationConfig config;
  config.duration_s = 3.0;
  config.relative_tolerance = 1e-12;
  config.absolute_tolerance = 1e-15;
  suspsim::Validate(config);

  const std::vector<suspsim::TimeWindow> windows{{"0-3s", 0.0, 3.0}, {"1-2s", 1.0, 2.0}};
  suspsim::WindowStats<MassSpring::Sample> stats(
      windows, {{"x_m", [](const MassSpring::Sample& s) { return s.x_m; }},
                {"v_m_per_s", [](const MassSpring::Sample& s) { return s.v_m_per_s; }}});
  const auto dir = std::filesystem::temp_directory_path() /
                   ("suspsim_custom_blocks_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto csv_path = dir / "trajectory.csv";
  suspsim::CsvWriter<MassSpring::Sample, MassSpringColumns> csv(csv_path, MassSpringColumns{});
  std::vector<MassSpring::Sample> kept;
  Both consumers{stats, csv, kept};

  const suspsim::SimulationStatus status = suspsim::SimulateClosedLoop(
      plant, pd, Direct{}, IdealActuator{}, config, State2{x0, 0.0}, consumers);
  ASSERT_TRUE(status.ok()) << status.message;
  stats.Finish();
  csv.Commit();

  // every sample, 1 ms apart, on the analytic solution
  ASSERT_EQ(kept.size(), 3001U);
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const MassSpring::Sample& s = kept[k];
    ASSERT_DOUBLE_EQ(s.t_s, 1e-3 * static_cast<double>(k));
    EXPECT_NEAR(s.x_m, exact.X(s.t_s), 1e-9 * x0) << "t = " << s.t_s;
    EXPECT_NEAR(s.v_m_per_s, exact.V(s.t_s), 1e-9 * x0 * wn) << "t = " << s.t_s;
    EXPECT_NEAR(s.force_N, -pd.kp_N_per_m * exact.X(s.t_s) - pd.kd_Ns_per_m * exact.V(s.t_s),
                1e-9 * x0 * (pd.kp_N_per_m + pd.kd_Ns_per_m * wn));
    EXPECT_NEAR(s.a_m_per_s2 * plant.mass_kg, -plant.stiffness_N_per_m * s.x_m + s.force_N, 1e-12);
  }

  // the window metrics: RMS and peak over the window's samples of the analytic solution
  for (std::size_t w = 0; w < windows.size(); ++w) {
    double sum_x2 = 0.0, sum_v2 = 0.0, peak_x = 0.0, peak_v = 0.0;
    int n = 0;
    for (int k = 0; k <= 3000; ++k) {
      const double t = 1e-3 * k;
      const bool last = k == 3000;
      if (t < windows[w].start_s - 1e-12 || (t > windows[w].end_s - 1e-12 && !last)) continue;
      if (last && windows[w].end_s < 3.0) continue;
      ++n;
      sum_x2 += exact.X(t) * exact.X(t);
      sum_v2 += exact.V(t) * exact.V(t);
      peak_x = std::max(peak_x, std::abs(exact.X(t)));
      peak_v = std::max(peak_v, std::abs(exact.V(t)));
    }
    const auto x = stats.Of(w, 0);
    const auto v = stats.Of(w, 1);
    SCOPED_TRACE(windows[w].name);
    EXPECT_EQ(x.num_samples, n);
    EXPECT_EQ(x.num_samples, w == 0 ? 3001 : 1000);
    EXPECT_NEAR(x.rms, std::sqrt(sum_x2 / n), 1e-9 * std::sqrt(sum_x2 / n));
    EXPECT_NEAR(v.rms, std::sqrt(sum_v2 / n), 1e-9 * std::sqrt(sum_v2 / n));
    EXPECT_NEAR(x.peak, peak_x, 1e-9 * peak_x);
    EXPECT_NEAR(v.peak, peak_v, 1e-9 * peak_v);
  }

  // the streamed CSV: the declared header, one row per sample, the same numbers to its ten digits
  std::string header;
  const auto rows = ReadCsv(csv_path, &header);
  EXPECT_EQ(header, "t_s,x_m,v_m_per_s,a_m_per_s2,force_N");
  ASSERT_EQ(rows.size(), kept.size());
  for (std::size_t k = 0; k < rows.size(); k += 7) {
    ASSERT_EQ(rows[k].size(), 5U);
    EXPECT_NEAR(rows[k][1], exact.X(rows[k][0]), 1e-9 * x0);
    EXPECT_NEAR(rows[k][2], exact.V(rows[k][0]), 1e-9 * x0 * wn);
  }
  std::filesystem::remove_all(dir);
}

/// A controller that commands 1 N plus the time of its measurement (s): the held force says
/// which instant computed it.
struct TimeStamp {
  using State = std::array<double, 0>;
  using Measurement = suspsim::StateMeasurement<State2>;
  State InitialState() const noexcept { return {}; }
  double Compute(const Measurement& y, const State&, State&) const noexcept { return 1.0 + y.t_s; }
  std::span<const std::string_view> SignalNames() const noexcept { return {}; }
  std::span<const std::string_view> StateNames() const noexcept { return {}; }
};

struct Keep {
  std::vector<MassSpring::Sample>& kept;
  void Begin(const suspsim::StreamInfo&) {}
  void Consume(const MassSpring::Sample& s) { kept.push_back(s); }
};

TEST(CustomBlocksTest, ComputationDelayActsWholePeriodsLater) {
  // Sampled at T = 10 ms with a delay of n periods: on [k T, (k + 1) T) the force is the one
  // computed at (k - n) T, and zero before n T.
  const MassSpring plant{2.0, 50.0};
  for (const std::uint32_t n : {0U, 1U, 3U}) {
    SCOPED_TRACE(n);
    suspsim::SimulationConfig config;
    config.duration_s = 0.2;
    config.control_period_s = 0.01;
    config.computation_delay_periods = n;
    suspsim::Validate(config);
    std::vector<MassSpring::Sample> kept;
    Keep keep{kept};
    const suspsim::SimulationStatus status = suspsim::SimulateClosedLoop(
        plant, TimeStamp{}, Direct{}, IdealActuator{}, config, State2{0.0, 0.0}, keep);
    ASSERT_TRUE(status.ok()) << status.message;
    ASSERT_EQ(kept.size(), 201U);
    for (std::size_t i = 0; i < kept.size(); ++i) {
      // the control instant of this sample (none at the horizon: the last one is 0.19 s)
      const long long k = std::min<long long>(static_cast<long long>(i) / 10, 19);
      const long long computed = k - static_cast<long long>(n);
      const double expected = computed < 0 ? 0.0 : 1.0 + 0.01 * static_cast<double>(computed);
      ASSERT_NEAR(kept[i].force_N, expected, 1e-12) << "t = " << kept[i].t_s;
    }
  }
}

}  // namespace

namespace {

/// A controller with a state: a first-order filter of the position, s' = -a s + b x, and the
/// force -g s. Sampled, its state must follow the exact zero-order-hold solution
///   s_{k+1} = e^{-a T} s_k + (1 - e^{-a T}) (b / a) x_k,
/// not one forward-Euler step s_k + T (-a s_k + b x_k).
struct FilteredPosition {
  using State = std::array<double, 1>;
  using Measurement = suspsim::StateMeasurement<State2>;
  double a_per_s;
  double b_per_s;
  double g_N_per_m;
  State InitialState() const noexcept { return {0.0}; }
  double Compute(const Measurement& y, const State& s, State& s_dot) const noexcept {
    s_dot[0] = -a_per_s * s[0] + b_per_s * y.x[0];
    return -g_N_per_m * s[0];
  }
  std::span<const std::string_view> SignalNames() const noexcept { return {}; }
  std::span<const std::string_view> StateNames() const noexcept { return {}; }
};

TEST(CustomBlocksTest, ControllerStateFollowsTheExactZeroOrderHold) {
  const MassSpring plant{2.0, 50.0};
  const FilteredPosition controller{20.0, 20.0, 30.0};
  suspsim::SimulationConfig config;
  config.duration_s = 0.5;
  config.control_period_s = 0.01;  // a T = 0.2: Euler would be off by about (a T)^2 / 2 = 2 %
  config.log_period_s = 0.01;
  suspsim::Validate(config);
  std::vector<MassSpring::Sample> kept;
  Keep keep{kept};
  const suspsim::SimulationStatus status = suspsim::SimulateClosedLoop(
      plant, controller, Direct{}, IdealActuator{}, config, State2{0.1, 0.0}, keep);
  ASSERT_TRUE(status.ok()) << status.message;
  ASSERT_EQ(kept.size(), 51U);
  // the force of instant k is -g s_k; rebuild s_k from the forces and check the recursion
  const double decay = std::exp(-controller.a_per_s * config.control_period_s);
  double worst = 0.0;
  for (std::size_t k = 0; k + 2 < kept.size(); ++k) {
    const double s_k = -kept[k].force_N / controller.g_N_per_m;
    const double s_next = -kept[k + 1].force_N / controller.g_N_per_m;
    const double exact =
        decay * s_k + (1.0 - decay) * controller.b_per_s / controller.a_per_s * kept[k].x_m;
    worst = std::max(worst, std::abs(s_next - exact));
  }
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
