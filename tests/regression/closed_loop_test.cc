// Closed-loop properties the controllers must have (docs/model.md section 8): error poles,
// the Back-PPF Lyapunov identity along a run, the frozen-weight decay of h, and the envelope
// on the paper scenario.
#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "suspsim/analysis/metrics.h"
#include "suspsim/control/controller_config.h"
#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/scenario/scenario.h"
#include "suspsim/simulation/simulator.h"

namespace suspsim {
namespace {

/// The paper scenario with the plant made nominal, no fault, and the given controller.
Scenario NominalScenario(ControllerKind kind) {
  Scenario s = BuiltinScenario("paper");
  s.truth = s.nominal;
  s.faults = FaultSchedule{};
  s.controller.kind = kind;
  return s;
}

int SignalIndex(const Trajectory& t, std::string_view name) {
  for (std::size_t i = 0; i < t.signal_names.size(); ++i) {
    if (t.signal_names[i] == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no signal " << name;
  return 0;
}

TEST(ClosedLoop, BacksteppingErrorPolesAreEigenvaluesOfTheLinearisedLoop) {
  const Scenario s = NominalScenario(ControllerKind::kBackstepping);
  const AnyController any = MakeController(s.controller, s.nominal);
  const auto& controller = std::get<Backstepping>(any);
  // x -> closed-loop plant derivative, flat road, no fault.
  auto f = [&](const HalfCarState& x) {
    Backstepping::State cs{}, ds{};
    const ControlOutput u = controller.Compute(Measurement{0.0, x}, cs, ds);
    const WheelForces w =
        SplitForces(u.command, s.nominal.cg_to_front_axle_m, s.nominal.cg_to_rear_axle_m);
    return CalcDerivatives(s.nominal, MomentArms::kConstant, x, RoadInput{}, w);
  };
  Eigen::Matrix<double, 8, 8> a;
  const double h = 1e-6;
  for (int j = 0; j < 8; ++j) {
    HalfCarState xp{}, xm{};
    xp[j] = h;
    xm[j] = -h;
    const HalfCarState fp = f(xp), fm = f(xm);
    for (int i = 0; i < 8; ++i) a(i, j) = (fp[i] - fm[i]) / (2 * h);
  }
  const Eigen::VectorXcd eig = a.eigenvalues();
  // s^2 + (k1 + k2) s + (1 + k1 k2) = 0 for each channel: -50 +/- sqrt(99).
  const double k1 = 40.0, k2 = 60.0;
  const double disc = std::sqrt((k1 + k2) * (k1 + k2) / 4.0 - (1.0 + k1 * k2));
  for (double pole : {-(k1 + k2) / 2.0 + disc, -(k1 + k2) / 2.0 - disc}) {
    int matches = 0;
    for (int i = 0; i < eig.size(); ++i) {
      if (std::abs(eig[i] - std::complex<double>(pole, 0.0)) < 1e-4 * std::abs(pole)) ++matches;
    }
    EXPECT_EQ(matches, 2) << "pole " << pole << " should appear once per channel";
  }
  EXPECT_NEAR(-(k1 + k2) / 2.0 + disc, -40.05, 0.01);
  EXPECT_NEAR(-(k1 + k2) / 2.0 - disc, -59.95, 0.01);
}

TEST(ClosedLoop, BackPpfLyapunovIdentityHoldsAlongARun) {
  Scenario s = NominalScenario(ControllerKind::kBacksteppingPpf);
  s.simulation.duration_s = 2.0;
  s.simulation.relative_tolerance = 1e-11;
  s.initial_state[kZs] = 0.03;     // inside 0.98 * 0.058 m
  s.initial_state[kPitch] = 0.15;  // inside 0.98 * pi/10 rad
  s.initial_state[kZsDot] = 0.1;
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const auto& tr = r.trajectory;
  const int z1 = SignalIndex(tr, "z1"), z2 = SignalIndex(tr, "z2");
  const int s1 = SignalIndex(tr, "s1_m_per_s"), s2 = SignalIndex(tr, "s2_rad_per_s");
  const int v1 = SignalIndex(tr, "v1"), v2 = SignalIndex(tr, "v2");
  const double dt = s.simulation.log_period_s;
  const double k1 = s.controller.backstepping_ppf.k1_per_s;
  const double k2 = s.controller.backstepping_ppf.k2_per_s;
  int checked = 0;
  for (std::size_t i = 2; i + 2 < tr.samples.size(); i += 7) {
    const auto& am = tr.samples[i - 2].signals;
    const auto& a = tr.samples[i - 1].signals;
    const auto& b = tr.samples[i].signals;
    const auto& c = tr.samples[i + 1].signals;
    const auto& cp = tr.samples[i + 2].signals;
    for (auto [v, z, sv] : {std::tuple{v1, z1, s1}, std::tuple{v2, z2, s2}}) {
      // Five-point derivative: error O(dt^4 V^(5)); V decays at up to ~2 k2 = 120 1/s, so the
      // relative error is about (120 dt)^4 / 30 = 7e-6 at dt = 1 ms.
      const double v_dot = (-cp[v] + 8.0 * c[v] - 8.0 * a[v] + am[v]) / (12.0 * dt);
      const double expected = -k1 * b[z] * b[z] - k2 * b[sv] * b[sv];
      EXPECT_NEAR(v_dot, expected, 1e-4 * std::abs(expected) + 1e-9) << "t = " << tr.samples[i].t_s;
      ++checked;
    }
  }
  EXPECT_GT(checked, 400);
  EXPECT_GT(tr.samples.front().signals[v1], 1e-3);  // the identity is tested on a real transient
}

TEST(ClosedLoop, AfppfWithFrozenWeightsDecaysAsExponential) {
  Scenario s = NominalScenario(ControllerKind::kAfppf);
  s.controller.afppf.zeta_v = 0.0;  // theta_dot = 0: the weights stay at 0
  s.controller.afppf.zeta_psi = 0.0;
  s.simulation.duration_s = 0.3;
  s.simulation.relative_tolerance = 1e-11;
  s.initial_state[kZs] = 0.02;
  s.initial_state[kPitch] = -0.1;
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const auto& tr = r.trajectory;
  const int h1 = SignalIndex(tr, "h1_per_s"), h2 = SignalIndex(tr, "h2_per_s");
  const double h1_0 = tr.samples.front().signals[h1];
  const double h2_0 = tr.samples.front().signals[h2];
  ASSERT_GT(std::abs(h1_0), 1.0);
  ASSERT_GT(std::abs(h2_0), 0.1);
  for (const Sample& smp : tr.samples) {
    const double e1 = h1_0 * std::exp(-s.controller.afppf.k1 * smp.t_s);
    const double e2 = h2_0 * std::exp(-s.controller.afppf.k2 * smp.t_s);
    EXPECT_NEAR(smp.signals[h1], e1, 1e-6 * std::abs(h1_0)) << "t = " << smp.t_s;
    EXPECT_NEAR(smp.signals[h2], e2, 1e-6 * std::abs(h2_0)) << "t = " << smp.t_s;
  }
}

class PaperEnvelope : public ::testing::TestWithParam<std::tuple<ControllerKind, bool>> {};

TEST_P(PaperEnvelope, StaysInsideForStableLawsAndIsReportedOtherwise) {
  const auto [kind, fault] = GetParam();
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = kind;
  if (!fault) s.faults = FaultSchedule{};
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_EQ(r.trajectory.samples.size(), 15001u);
  const auto exits = FindEnvelopeExits(r.trajectory, s.heave_envelope, s.pitch_envelope);
  if (kind == ControllerKind::kAfppfPrinted) {
    // E5: the printed law is nearly passive and leaves the envelope; it must be reported and
    // keep running with finite values (eta is clamped).
    EXPECT_GT(exits.size(), 10u);
    bool clamped = false;
    for (const Sample& smp : r.trajectory.samples) {
      clamped = clamped || smp.clamped_heave || smp.clamped_pitch;
      ASSERT_TRUE(std::isfinite(smp.commanded.heave_N) && std::isfinite(smp.commanded.pitch_Nm));
    }
    EXPECT_TRUE(clamped);
  } else {
    EXPECT_TRUE(exits.empty()) << exits.size() << " exits, first on " << exits.front().channel
                               << " at " << exits.front().start_s << " s";
  }
}

INSTANTIATE_TEST_SUITE_P(Controllers, PaperEnvelope,
                         ::testing::Combine(::testing::Values(ControllerKind::kBackstepping,
                                                              ControllerKind::kBacksteppingPpf,
                                                              ControllerKind::kAfppfPrinted,
                                                              ControllerKind::kAfppf),
                                            ::testing::Bool()));

}  // namespace
}  // namespace suspsim
