// afppf-ftc (docs/ftc-design.md): the law's algebra, the observer and adaptation derivatives
// against their formulas, the design targets T1-T8 (docs/ftc-design.md, section 5) on the paper
// scenario (measured ratios against back-ppf, with the values in the failure messages), the
// envelope, and a sweep of fault effectiveness and bias in which every estimate and the control
// stay bounded.
#include <array>
#include <cmath>
#include <string>
#include <tuple>
#include <variant>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "suspsim/analysis/metrics.h"
#include "suspsim/control/controller_config.h"
#include "suspsim/control/controllers/afppf_ftc.h"
#include "suspsim/control/fuzzy_basis.h"
#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/output.h"
#include "suspsim/scenario/scenario.h"

namespace suspsim {
namespace {

const HalfCarParams kNominal{};

TEST(AfppfFtcTest, ZeroForceAtRestOnTheNominalPlant) {
  const AfppfFtc law(AfppfFtcGains{}, kNominal);
  for (const double t : {0.0, 1.0, 7.5}) {
    AfppfFtc::State s_dot{};
    s_dot.fill(42.0);
    const ControlOutput out =
        law.Compute(Measurement{t, HalfCarState{}}, law.InitialState(), s_dot);
    EXPECT_EQ(out.command.heave_N, 0.0);
    EXPECT_EQ(out.command.pitch_Nm, 0.0);
    for (const double v : s_dot) EXPECT_EQ(v, 0.0);
  }
}

TEST(AfppfFtcTest, ValidatesGains) {
  AfppfFtcGains g;
  g.observer_bandwidth_per_s = 600.0;
  EXPECT_THROW(AfppfFtc(g, kNominal), std::invalid_argument);
  g = {};
  g.mu_min = 0.0;
  EXPECT_THROW(AfppfFtc(g, kNominal), std::invalid_argument);
  g = {};
  g.barrier_rate_heave_per_s = -1.0;
  EXPECT_THROW(AfppfFtc(g, kNominal), std::invalid_argument);
  g = {};
  g.fuzzy_rate_pitch_per_s2 = std::nan("");
  EXPECT_THROW(AfppfFtc(g, kNominal), std::invalid_argument);
}

/// Every part on, at a state inside the envelope, with non-trivial estimates.
struct Probe {
  AfppfFtcGains gains;
  AfppfFtc::State s{};
  Measurement y{1.25, {0.004, -0.05, 0.01, 0.08, 0.02, 0.6, -0.015, -0.4}};
  Probe() {
    gains.fuzzy_rate_heave_per_s2 = 1e5;
    gains.fuzzy_rate_pitch_per_s2 = 2e5;
    gains.fuzzy_leakage_per_s = 0.7;
    gains.mu_rate_heave = 1e4;
    gains.mu_rate_pitch = 3.0;
    gains.bias_rate_heave = 2e9;
    gains.bias_rate_pitch = 3e7;
    for (int ch = 0; ch < 2; ++ch) {
      const int o = ch * AfppfFtc::kChannelStates;
      s[static_cast<std::size_t>(o + AfppfFtc::kP)] = 0.3 - 0.5 * ch;
      s[static_cast<std::size_t>(o + AfppfFtc::kMuDev)] = -0.3 + 0.1 * ch;
      s[static_cast<std::size_t>(o + AfppfFtc::kPhiHat)] = 50.0 + 20.0 * ch;
      for (int j = 0; j < AfppfFtc::kRules; ++j) {
        s[static_cast<std::size_t>(o + AfppfFtc::kTheta + j)] = 0.01 * (j - 12) * (1 + ch);
      }
    }
  }
};

TEST(AfppfFtcTest, ObserverAndAdaptationDerivativesMatchTheirFormulas) {
  const Probe p;
  const AfppfFtc law(p.gains, kNominal);
  AfppfFtc::State s_dot{};
  const ControlOutput out = law.Compute(p.y, p.s, s_dot);
  const BodyLoads loads = CalcSuspensionBodyLoads(kNominal, p.y.x);
  const double w = p.gains.observer_bandwidth_per_s;
  constexpr std::array<double, 5> kCentres{-1.0, -0.5, 0.0, 0.5, 1.0};
  const FuzzyRuleBase rules = GridRuleBase(2, kCentres.data(), 5, 0.25);

  struct Channel {
    int offset;
    double v, load, inertia, command, s, d_hat, mu_hat, fuzzy, gamma_f, gamma_mu, gamma_phi;
    const PerformanceEnvelope* env;
    double e;
  };
  const std::array<Channel, 2> channels{{
      {0, p.y.x[kZsDot], loads.heave_N, kNominal.sprung_mass_kg, out.command.heave_N,
       out.signals[2], out.signals[4], out.signals[6], out.signals[8],
       p.gains.fuzzy_rate_heave_per_s2, p.gains.mu_rate_heave, p.gains.bias_rate_heave,
       &p.gains.heave, p.y.x[kZs]},
      {AfppfFtc::kChannelStates, p.y.x[kPitchDot], -loads.pitch_Nm, kNominal.pitch_inertia_kg_m2,
       out.command.pitch_Nm, out.signals[3], out.signals[5], out.signals[7], out.signals[9],
       p.gains.fuzzy_rate_pitch_per_s2, p.gains.mu_rate_pitch, p.gains.bias_rate_pitch,
       &p.gains.pitch, p.y.x[kPitch]},
  }};
  for (const Channel& c : channels) {
    const auto at = [&](int i) { return p.s[static_cast<std::size_t>(c.offset + i)]; };
    const auto dot = [&](int i) { return s_dot[static_cast<std::size_t>(c.offset + i)]; };
    // d_hat = p + omega_o v
    EXPECT_NEAR(c.d_hat, at(AfppfFtc::kP) + w * c.v, 1e-12 * (1.0 + std::abs(c.d_hat)));
    // F* = (F_des - phi_hat)/mu_hat  =>  a_cmd = (mu_hat F* + phi_hat - l)/J
    EXPECT_DOUBLE_EQ(c.mu_hat, 1.0 + at(AfppfFtc::kMuDev));
    const double a_cmd = (c.mu_hat * c.command + at(AfppfFtc::kPhiHat) - c.load) / c.inertia;
    // p_dot = -omega_o (d_hat + a_cmd)
    EXPECT_NEAR(dot(AfppfFtc::kP), -w * (c.d_hat + a_cmd), 1e-9 * w * (1.0 + std::abs(a_cmd)));
    // mu_hat_dot = gamma_mu s F*/J (inside the projection bounds), phi_hat_dot = gamma_phi s/J
    EXPECT_NEAR(dot(AfppfFtc::kMuDev), c.gamma_mu * c.s * c.command / c.inertia,
                1e-12 * std::abs(c.gamma_mu * c.s * c.command / c.inertia) + 1e-300);
    EXPECT_NEAR(dot(AfppfFtc::kPhiHat), c.gamma_phi * c.s / c.inertia,
                1e-12 * std::abs(c.gamma_phi * c.s / c.inertia) + 1e-300);
    // theta_dot = gamma_f s S(X) - sigma_f theta, X = [eta/beta, eta_dot/omega_x]
    const TransformedError te = TransformError(*c.env, p.y.t_s, c.e, c.v);
    const std::array<double, 2> x{te.eta / 0.98,
                                  te.w / te.delta.delta / p.gains.fuzzy_rate_scale_per_s};
    FuzzyVector basis{};
    EvaluateBasis(rules, x.data(), basis.data());
    double fuzzy = 0.0;
    for (int j = 0; j < AfppfFtc::kRules; ++j) {
      const double theta = at(AfppfFtc::kTheta + j);
      fuzzy += theta * basis[static_cast<std::size_t>(j)];
      const double expected = c.gamma_f * c.s * basis[static_cast<std::size_t>(j)] -
                              p.gains.fuzzy_leakage_per_s * theta;
      EXPECT_NEAR(dot(AfppfFtc::kTheta + j), expected, 1e-12 * (1.0 + std::abs(expected)));
    }
    EXPECT_NEAR(c.fuzzy, fuzzy, 1e-12);
  }
}

TEST(AfppfFtcTest, FuzzyTermOffSkipsTheBasisWithTheSameResult) {
  // gamma_f = 0 (the chosen design) and theta = 0: theta^T S = 0 for any S, so the basis is
  // skipped. The full path is forced by theta = 1e-300 on every weight, whose term 1e-300 sum S
  // = 1e-300 is far below the rounding of everything else: the commands, every other signal
  // and the other derivatives must be equal exactly, and the full path's fuzzy output must be
  // 1e-300 (it ran). Every other part is on, with non-trivial estimates.
  Probe p;
  p.gains.fuzzy_rate_heave_per_s2 = 0.0;
  p.gains.fuzzy_rate_pitch_per_s2 = 0.0;
  for (int ch = 0; ch < 2; ++ch) {
    for (int j = 0; j < AfppfFtc::kRules; ++j) {
      p.s[static_cast<std::size_t>(ch * AfppfFtc::kChannelStates + AfppfFtc::kTheta + j)] = 0.0;
    }
  }
  const AfppfFtc law(p.gains, kNominal);
  const double sigma = p.gains.fuzzy_leakage_per_s;
  const std::array<Measurement, 3> ys{{
      p.y,
      {1.0, {0.002, 0.01, 0.01, -0.02, 0.001, 0.1, -0.001, 0.05}},  // the benchmark's
      {6.0, {0.3, -1.5, 0.0, 0.0, 0.2, 3.0, 0.0, 0.0}},             // beyond the envelope
  }};
  for (const Measurement& y : ys) {
    for (int ch = 0; ch < 2; ++ch) {
      const int o = ch * AfppfFtc::kChannelStates;
      AfppfFtc::State skipped_dot{};
      skipped_dot.fill(42.0);  // every derivative must be written
      const ControlOutput skipped = law.Compute(y, p.s, skipped_dot);
      AfppfFtc::State s_full = p.s;
      for (int j = 0; j < AfppfFtc::kRules; ++j) {
        s_full[static_cast<std::size_t>(o + AfppfFtc::kTheta + j)] = 1e-300;
      }
      AfppfFtc::State full_dot{};
      full_dot.fill(-42.0);
      const ControlOutput full = law.Compute(y, s_full, full_dot);
      const std::string where = fmt::format("t = {}, channel {}", y.t_s, ch + 1);
      EXPECT_EQ(full.command.heave_N, skipped.command.heave_N) << where;
      EXPECT_EQ(full.command.pitch_Nm, skipped.command.pitch_Nm) << where;
      for (std::size_t i = 0; i < 10; ++i) {
        if (i == static_cast<std::size_t>(8 + ch)) continue;
        EXPECT_EQ(full.signals[i], skipped.signals[i]) << where << ", signal " << i;
      }
      EXPECT_EQ(skipped.signals[static_cast<std::size_t>(8 + ch)], 0.0) << where;
      EXPECT_NEAR(full.signals[static_cast<std::size_t>(8 + ch)], 1e-300, 1e-314) << where;
      for (int i = 0; i < 2 * AfppfFtc::kChannelStates; ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        if (i >= o + AfppfFtc::kTheta && i < o + AfppfFtc::kChannelStates) {
          EXPECT_EQ(skipped_dot[k], 0.0) << where << ", state " << i;  // -sigma_f 0
          EXPECT_EQ(full_dot[k], -sigma * 1e-300) << where << ", state " << i;
        } else {
          EXPECT_EQ(full_dot[k], skipped_dot[k]) << where << ", state " << i;
        }
      }
    }
  }

  // gamma_f > 0 with theta = 0 is not skipped: theta_dot = gamma_f s S, not 0 (heave skips,
  // pitch does not)
  p.gains.fuzzy_rate_pitch_per_s2 = 2e5;
  const AfppfFtc pitch_on(p.gains, kNominal);
  AfppfFtc::State s_dot{};
  const ControlOutput out = pitch_on.Compute(p.y, p.s, s_dot);
  const double s2 = out.signals[3];
  const TransformedError te =
      TransformError(p.gains.pitch, p.y.t_s, p.y.x[kPitch], p.y.x[kPitchDot]);
  const std::array<double, 2> x{te.eta / 0.98, te.eta_dot / p.gains.fuzzy_rate_scale_per_s};
  constexpr std::array<double, 5> kCentres{-1.0, -0.5, 0.0, 0.5, 1.0};
  FuzzyVector basis{};
  EvaluateBasis(GridRuleBase(2, kCentres.data(), 5, 0.25), x.data(), basis.data());
  for (int j = 0; j < AfppfFtc::kRules; ++j) {
    const double expected = 2e5 * s2 * basis[static_cast<std::size_t>(j)];
    ASSERT_NE(expected, 0.0);
    EXPECT_NEAR(s_dot[static_cast<std::size_t>(AfppfFtc::kChannelStates + AfppfFtc::kTheta + j)],
                expected, 1e-12 * std::abs(expected))
        << j;
    EXPECT_EQ(s_dot[static_cast<std::size_t>(AfppfFtc::kTheta + j)], 0.0) << j;
  }
  EXPECT_EQ(out.signals[8], 0.0);
  EXPECT_EQ(out.signals[9], 0.0);  // theta = 0: no fuzzy force yet, only its adaptation
}

TEST(AfppfFtcTest, EffectivenessProjectionHoldsTheBounds) {
  Probe p;
  const AfppfFtc law(p.gains, kNominal);
  AfppfFtc::State s_dot{};
  // compute the unprojected sign of the heave rate, then park mu_hat on the bound it pushes at
  law.Compute(p.y, p.s, s_dot);
  const double rate = s_dot[AfppfFtc::kMuDev];
  ASSERT_NE(rate, 0.0);
  p.s[AfppfFtc::kMuDev] = rate < 0.0 ? p.gains.mu_min - 1.0 : 0.0;
  law.Compute(p.y, p.s, s_dot);
  EXPECT_EQ(s_dot[AfppfFtc::kMuDev], 0.0);
  // and the value used is clamped to [mu_min, 1] even if the state overshoots
  p.s[AfppfFtc::kMuDev] = -3.0;
  const ControlOutput out = law.Compute(p.y, p.s, s_dot);
  EXPECT_EQ(out.signals[6], p.gains.mu_min);
}

TEST(AfppfFtcTest, ObserverLearnsAConstantBiasOnTheNominalPlant) {
  // nominal plant, flat road, a pure heave bias of 600 N: d = 600/1200 = 0.5 m/s^2 in steady
  // state, and d_hat must converge to it (the observer is the lumped-force estimate)
  Scenario s = BuiltinScenario("paper");
  s.truth = s.nominal;
  s.road = FlatRoad{};
  s.faults = FaultSchedule{};
  s.faults.heave = {FaultWindow{0.5, 5.0, 1.0, 600.0}};
  s.simulation.duration_s = 3.0;
  s.controller.kind = ControllerKind::kAfppfFtc;
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const Sample& last = r.trajectory.samples.back();
  // the nominal model predicts e_ddot = a_cmd; the plant adds phi/m: d = +0.5 m/s^2
  EXPECT_NEAR(last.signals[4], 600.0 / 1200.0, 1e-6);
  EXPECT_NEAR(last.signals[5], 0.0, 1e-6);  // and no pitch disturbance is invented
}

// ---- the design targets (docs/ftc-design.md, section 5) on the paper scenario ------------

struct PaperRuns {
  RunReport ftc_on, ftc_off, bp_on, bp_off;
};

RunReport Run(ControllerKind kind, bool fault) {
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = kind;
  if (!fault) s.faults = FaultSchedule{};
  const SimulationResult r = Simulate(s);
  return MakeRunReport(r, s.metric_windows, s.heave_envelope, s.pitch_envelope);
}

const PaperRuns& Runs() {
  static const PaperRuns runs{
      Run(ControllerKind::kAfppfFtc, true), Run(ControllerKind::kAfppfFtc, false),
      Run(ControllerKind::kBacksteppingPpf, true), Run(ControllerKind::kBacksteppingPpf, false)};
  return runs;
}

const WindowMetrics& Window(const RunReport& r, const std::string& name) {
  for (const WindowMetrics& m : r.windows) {
    if (m.window.name == name) return m;
  }
  ADD_FAILURE() << "no window " << name;
  return r.windows.front();
}

/// Asserts value <= limit * reference (strict: <) and prints the measured ratio.
void ExpectRatio(double value, double reference, double limit, const std::string& what,
                 bool strict = false) {
  const double ratio = value / reference;
  const std::string msg =
      fmt::format("{}: afppf-ftc {:.5g}, back-ppf {:.5g}, ratio {:.4f}, limit {}", what, value,
                  reference, ratio, limit);
  if (strict) {
    EXPECT_LT(ratio, limit) << msg;
  } else {
    EXPECT_LE(ratio, limit) << msg;
  }
}

TEST(AfppfFtcPaperTargets, FaultCompensationOver5p5To10s) {
  const PaperRuns& r = Runs();
  ASSERT_TRUE(r.ftc_on.status.ok());
  const WindowMetrics& x = Window(r.ftc_on, "5.5-10s");
  const WindowMetrics& b = Window(r.bp_on, "5.5-10s");
  // the paper's 68.1 % reduction: at most 31.9 % of back-ppf's RMS heave acceleration
  ExpectRatio(x.rms_zs_ddot_m_per_s2, b.rms_zs_ddot_m_per_s2, 0.319, "RMS z_s'' 5.5-10 s");
  ExpectRatio(x.rms_pitch_ddot_rad_per_s2, b.rms_pitch_ddot_rad_per_s2, 1.0, "RMS psi'' 5.5-10 s",
              /*strict=*/true);
}

TEST(AfppfFtcPaperTargets, WholeRunAndFaultWindowAccelerations) {
  const PaperRuns& r = Runs();
  for (const char* w : {"0-15s", "5-10s"}) {
    const WindowMetrics& x = Window(r.ftc_on, w);
    const WindowMetrics& b = Window(r.bp_on, w);
    ExpectRatio(x.rms_zs_ddot_m_per_s2, b.rms_zs_ddot_m_per_s2, 1.1,
                fmt::format("RMS z_s'' {}", w));
    ExpectRatio(x.rms_pitch_ddot_rad_per_s2, b.rms_pitch_ddot_rad_per_s2, 1.1,
                fmt::format("RMS psi'' {}", w));
  }
  // peaks after the onset (5-10 s holds the onset step) and after the end (2-15 s holds the
  // step at t = 10 s, the largest after the start-up)
  for (const char* w : {"5-10s", "2-15s"}) {
    const WindowMetrics& x = Window(r.ftc_on, w);
    const WindowMetrics& b = Window(r.bp_on, w);
    ExpectRatio(x.peak_zs_ddot_m_per_s2, b.peak_zs_ddot_m_per_s2, 1.1,
                fmt::format("peak z_s'' {}", w));
    ExpectRatio(x.peak_pitch_ddot_rad_per_s2, b.peak_pitch_ddot_rad_per_s2, 1.1,
                fmt::format("peak psi'' {}", w));
  }
}

TEST(AfppfFtcPaperTargets, SuspensionTireAndForce) {
  const PaperRuns& r = Runs();
  const WindowMetrics& x = Window(r.ftc_on, "0-15s");
  const WindowMetrics& b = Window(r.bp_on, "0-15s");
  ExpectRatio(x.peak_abs_rsd_front, b.peak_abs_rsd_front, 1.1, "peak |RSD| front");
  ExpectRatio(x.peak_abs_rsd_rear, b.peak_abs_rsd_rear, 1.1, "peak |RSD| rear");
  ExpectRatio(x.peak_abs_rtf_front, b.peak_abs_rtf_front, 1.1, "peak RTF front");
  ExpectRatio(x.peak_abs_rtf_rear, b.peak_abs_rtf_rear, 1.1, "peak RTF rear");
  ExpectRatio(x.rms_front_force_N, b.rms_front_force_N, 1.2, "RMS F_uf");
  ExpectRatio(x.rms_rear_force_N, b.rms_rear_force_N, 1.2, "RMS F_ur");
  ExpectRatio(x.rms_heave_force_N, b.rms_heave_force_N, 1.2, "RMS F_v");
  ExpectRatio(x.rms_pitch_moment_Nm, b.rms_pitch_moment_Nm, 1.2, "RMS F_psi");
}

TEST(AfppfFtcPaperTargets, FaultOffNoMetricWorseThanBackPpfByMoreThan10Percent) {
  const PaperRuns& r = Runs();
  ASSERT_TRUE(r.ftc_off.status.ok());
  for (const WindowMetrics& x : r.ftc_off.windows) {
    const WindowMetrics& b = Window(r.bp_off, x.window.name);
    const std::array<std::tuple<const char*, double, double>, 16> m{{
        {"RMS z_s", x.rms_zs_m, b.rms_zs_m},
        {"peak z_s", x.peak_zs_m, b.peak_zs_m},
        {"RMS psi", x.rms_pitch_rad, b.rms_pitch_rad},
        {"peak psi", x.peak_pitch_rad, b.peak_pitch_rad},
        {"RMS z_s''", x.rms_zs_ddot_m_per_s2, b.rms_zs_ddot_m_per_s2},
        {"peak z_s''", x.peak_zs_ddot_m_per_s2, b.peak_zs_ddot_m_per_s2},
        {"RMS psi''", x.rms_pitch_ddot_rad_per_s2, b.rms_pitch_ddot_rad_per_s2},
        {"peak psi''", x.peak_pitch_ddot_rad_per_s2, b.peak_pitch_ddot_rad_per_s2},
        {"peak |RSD| f", x.peak_abs_rsd_front, b.peak_abs_rsd_front},
        {"peak |RSD| r", x.peak_abs_rsd_rear, b.peak_abs_rsd_rear},
        {"peak RTF f", x.peak_abs_rtf_front, b.peak_abs_rtf_front},
        {"peak RTF r", x.peak_abs_rtf_rear, b.peak_abs_rtf_rear},
        {"RMS F_v", x.rms_heave_force_N, b.rms_heave_force_N},
        {"RMS F_psi", x.rms_pitch_moment_Nm, b.rms_pitch_moment_Nm},
        {"RMS F_uf", x.rms_front_force_N, b.rms_front_force_N},
        {"RMS F_ur", x.rms_rear_force_N, b.rms_rear_force_N},
    }};
    for (const auto& [name, value, reference] : m) {
      ExpectRatio(value, reference, 1.1, fmt::format("fault off, {} {}", name, x.window.name));
    }
  }
}

TEST(AfppfFtcPaperTargets, BothErrorsStayInsideTheEnvelope) {
  const PaperRuns& r = Runs();
  EXPECT_TRUE(r.ftc_on.envelope_exits.empty())
      << r.ftc_on.envelope_exits.size() << " exits, first at "
      << (r.ftc_on.envelope_exits.empty() ? 0.0 : r.ftc_on.envelope_exits.front().start_s);
  EXPECT_TRUE(r.ftc_off.envelope_exits.empty());
}

// ---- robustness: effectiveness 1.0 .. 0.2, bias up to 2 kN ------------------------------

class AfppfFtcFaultSweep : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(AfppfFtcFaultSweep, EstimatesStayBoundedAndControlFinite) {
  const auto [mu, bias] = GetParam();
  Scenario s = BuiltinScenario("paper");
  s.controller.kind = ControllerKind::kAfppfFtc;
  s.faults = FaultSchedule{};
  s.faults.heave = {FaultWindow{5.0, 10.0, mu, bias}};
  s.faults.pitch = {FaultWindow{5.0, 10.0, mu, bias}};  // N m on the pitch channel
  const SimulationResult r = Simulate(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  double max_d_hat = 0.0;
  double max_force = 0.0;
  for (const Sample& smp : r.trajectory.samples) {
    for (const double v : smp.signals) ASSERT_TRUE(std::isfinite(v)) << "t = " << smp.t_s;
    ASSERT_TRUE(std::isfinite(smp.commanded.heave_N) && std::isfinite(smp.commanded.pitch_Nm));
    max_d_hat = std::max({max_d_hat, std::abs(smp.signals[4]), std::abs(smp.signals[5])});
    max_force =
        std::max({max_force, std::abs(smp.commanded.heave_N), std::abs(smp.commanded.pitch_Nm)});
  }
  // bounded by what the physics needs (a 2 kN bias over 1200 kg is 1.7 m/s^2; the lost
  // effectiveness of a ~1e4 N m pitch command over 600 kg m^2 is ~70 rad/s^2), not by luck
  EXPECT_LT(max_d_hat, 500.0) << "mu " << mu << " bias " << bias;
  EXPECT_LT(max_force, 2e5) << "mu " << mu << " bias " << bias;
  const std::vector<EnvelopeEpisode> exits =
      FindEnvelopeExits(r.trajectory, s.heave_envelope, s.pitch_envelope);
  EXPECT_TRUE(exits.empty()) << "mu " << mu << " bias " << bias << ": " << exits.size()
                             << " envelope exits";
}

INSTANTIATE_TEST_SUITE_P(EffectivenessAndBias, AfppfFtcFaultSweep,
                         ::testing::Combine(::testing::Values(1.0, 0.8, 0.6, 0.4, 0.2),
                                            ::testing::Values(0.0, 1000.0, 2000.0)));

}  // namespace
}  // namespace suspsim
