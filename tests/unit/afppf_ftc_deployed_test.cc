// afppf-ftc designed for a lagging, force-limited actuator (docs/ftc-design.md, section 7): the
// gains ForActuators derives from the chain, the law's derivatives against their formulas, the
// sampled-data law converging to its continuous-time form, and the closed loop in the
// deployment chain with the exact state on the shipped scenarios and on two chains that are not
// shipped (a 20 Hz actuator, a 500 Hz controller). Every number asserted here is in the docs.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "suspsim/analysis/saturation_episodes.h"
#include "suspsim/control/controllers/afppf_ftc.h"
#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/run_case.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/vehicle/detail/half_car_inline.h"

namespace suspsim {
namespace {

const std::string kDeployment = std::string(SUSPSIM_SOURCE_DIR) + "/scenarios/deployment/";
const HalfCarParams kNominal{};

TEST(AfppfFtcDeployed, ForActuatorsDerivesEveryGainFromTheChain) {
  const AfppfFtcGains g = ForActuators(AfppfFtcGains{}, FtcChain{.actuator_bandwidth_Hz = 30.0,
                                                                 .actuator_max_force_N = 6000.0,
                                                                 .control_period_s = 1e-3,
                                                                 .computation_delay_periods = 1});
  const double w_a = 2.0 * std::numbers::pi * 30.0;  // 188.5 rad/s
  EXPECT_DOUBLE_EQ(g.observer_bandwidth_per_s, w_a / 4.0);
  EXPECT_DOUBLE_EQ(g.k2_per_s, w_a / 6.0);
  EXPECT_DOUBLE_EQ(g.k1_per_s, w_a / 9.0);
  EXPECT_DOUBLE_EQ(g.barrier_rate_heave_per_s, w_a / 18.0);
  EXPECT_DOUBLE_EQ(g.barrier_rate_pitch_per_s, w_a / 18.0);
  // the lag's time constant 5.305 ms, one period of delay and half a period of hold
  EXPECT_NEAR(g.command_lead_s, 5.305e-3 + 1.5e-3, 1e-6);
  EXPECT_EQ(g.actuator_max_force_N, 6000.0);
  EXPECT_EQ(g.heave.eta_knee_fraction, 0.9);  // the smooth saturation of eta
  EXPECT_EQ(g.pitch.eta_knee_fraction, 0.9);
  PerformanceEnvelope kept = g.heave;
  kept.eta_knee_fraction = 0.0;
  EXPECT_EQ(kept, AfppfFtcGains{}.heave);  // the envelopes are kept otherwise
  EXPECT_EQ(g.auxiliary_gain, 0.0);
  EXPECT_THROW(ForActuators(AfppfFtcGains{}, FtcChain{.actuator_bandwidth_Hz = 0.0}),
               std::invalid_argument);
  AfppfFtcGains bad = g;
  bad.command_lead_s = 0.2;
  EXPECT_THROW(AfppfFtc(bad, kNominal), std::invalid_argument);
}

// The derivatives of the observer, the actuator model and the lead filter, at a state where
// each is non-trivial and the front command is beyond the limit.
TEST(AfppfFtcDeployed, DerivativesMatchTheirFormulas) {
  AfppfFtcGains g = ForActuators(AfppfFtcGains{}, FtcChain{.actuator_bandwidth_Hz = 30.0,
                                                           .actuator_max_force_N = 1500.0,
                                                           .control_period_s = 1e-3,
                                                           .computation_delay_periods = 1});
  g.auxiliary_gain = 1.0;
  const AfppfFtc law(g, kNominal);
  AfppfFtc::State s{};
  s[AfppfFtc::kP] = 0.3;
  s[AfppfFtc::kChannelStates + AfppfFtc::kP] = -0.7;
  s[AfppfFtc::kActuatorModel] = 800.0;
  s[AfppfFtc::kActuatorModel + 1] = -450.0;
  s[AfppfFtc::kLeadFilter] = 1200.0;
  s[AfppfFtc::kLeadFilter + 1] = -300.0;
  const std::array<double, 4> aux{2e-3, -0.01, -4e-3, 0.03};  // lambda1, lambda2 heave, pitch
  std::copy(aux.begin(), aux.end(), s.begin() + AfppfFtc::kAuxiliary);
  const Measurement y{1.25, {0.004, -0.05, 0.01, 0.08, 0.02, 0.6, -0.015, -0.4}};
  AfppfFtc::State s_dot{};
  s_dot.fill(42.0);
  const ControlOutput out = law.Compute(y, s, s_dot);

  const double c = kNominal.cg_to_front_axle_m;
  const double d = kNominal.cg_to_rear_axle_m;
  const WheelForces command = SplitForces(out.command, c, d);
  const double w_a = 2.0 * std::numbers::pi * 30.0;
  ASSERT_GT(std::abs(command.front_N), 1500.0) << "the probe should saturate the front";
  EXPECT_NEAR(s_dot[AfppfFtc::kActuatorModel],
              w_a * (std::clamp(command.front_N, -1500.0, 1500.0) - 800.0), 1e-9 * w_a * 1500.0);
  EXPECT_NEAR(s_dot[AfppfFtc::kActuatorModel + 1],
              w_a * (std::clamp(command.rear_N, -1500.0, 1500.0) + 450.0), 1e-9 * w_a * 1500.0);
  // command = want + lead * w_l (want - filter), filter_dot = w_l (want - filter)
  const double w_l = g.lead_filter_per_s;
  const double want_f =
      (command.front_N + g.command_lead_s * w_l * 1200.0) / (1.0 + g.command_lead_s * w_l);
  EXPECT_NEAR(s_dot[AfppfFtc::kLeadFilter], w_l * (want_f - 1200.0), 1e-9 * w_l * 1e4);
  // the observers: d_hat = p + w_o v, p_dot = -w_o (d_hat + (delivered - load)/J)
  const double w_o = g.observer_bandwidth_per_s;
  const double d_hat1 = 0.3 + w_o * y.x[kZsDot];
  EXPECT_NEAR(out.signals[4], d_hat1, 1e-12);
  const VirtualForces delivered = CombineForces({800.0, -450.0}, c, d);
  const BodyLoads loads = detail::SuspensionBodyLoadsOf(kNominal, y.x);
  EXPECT_NEAR(s_dot[AfppfFtc::kP],
              -w_o * (d_hat1 + (delivered.heave_N - loads.heave_N) / kNominal.sprung_mass_kg),
              1e-9);
  const double d_hat2 = -0.7 + w_o * y.x[kPitchDot];
  EXPECT_NEAR(
      s_dot[AfppfFtc::kChannelStates + AfppfFtc::kP],
      -w_o * (d_hat2 + (delivered.pitch_Nm + loads.pitch_Nm) / kNominal.pitch_inertia_kg_m2), 1e-9);
  // the auxiliary system: lambda1' = -k1 lambda1 + lambda2, lambda2' = -k2 lambda2 + Delta/J,
  // Delta the wanted force beyond the limit
  const double want_r =
      (command.rear_N + g.command_lead_s * w_l * -300.0) / (1.0 + g.command_lead_s * w_l);
  const WheelForces lost_w{std::clamp(want_f, -1500.0, 1500.0) - want_f,
                           std::clamp(want_r, -1500.0, 1500.0) - want_r};
  ASSERT_NE(lost_w.front_N, 0.0);
  const VirtualForces lost = CombineForces(lost_w, c, d);
  const auto aux_dot = [&](int i) { return s_dot[AfppfFtc::kAuxiliary + i]; };
  EXPECT_NEAR(aux_dot(0), -g.k1_per_s * aux[0] + aux[1], 1e-12);
  EXPECT_NEAR(aux_dot(1), -g.k2_per_s * aux[1] + lost.heave_N / kNominal.sprung_mass_kg, 1e-9);
  EXPECT_NEAR(aux_dot(2), -g.k1_per_s * aux[2] + aux[3], 1e-12);
  EXPECT_NEAR(aux_dot(3), -g.k2_per_s * aux[3] + lost.pitch_Nm / kNominal.pitch_inertia_kg_m2,
              1e-9);
  // the parts of the ideal-actuator design are at rest
  for (int j = AfppfFtc::kMuDev; j < AfppfFtc::kChannelStates; ++j) {
    EXPECT_EQ(s_dot[static_cast<std::size_t>(j)], 0.0);
  }
}

// The paper's deployment case with the exact state, no computation delay, 2 s: the sampled-data
// law's observer estimate converges to the continuous-time law's, first order in the period.
TEST(AfppfFtcDeployed, SampledObserverConvergesToTheContinuousOneAtFirstOrder) {
  Scenario base = LoadScenarioFile(kDeployment + "paper.toml");
  base.controller.kind = ControllerKind::kAfppfFtc;
  base.sensors.feedback = Feedback::kState;
  base.simulation.duration_s = 2.0;
  base.simulation.computation_delay_periods = 0;
  CaseOptions keep;
  keep.keep_trajectory = true;
  const auto run_at = [&](double period_s) {
    Scenario s = base;
    s.simulation.control_period_s = period_s;
    CaseRun run = RunCase(s, keep);
    EXPECT_TRUE(run.status.ok()) << run.status.message;
    return run.trajectory;
  };
  const Trajectory continuous = run_at(0.0);
  std::vector<double> errors;
  for (const double period : {4e-4, 2e-4, 1e-4}) {
    const Trajectory sampled = run_at(period);
    ASSERT_EQ(sampled.samples.size(), continuous.samples.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < sampled.samples.size(); ++i) {
      worst = std::max(worst,
                       std::abs(sampled.samples[i].signals[4] - continuous.samples[i].signals[4]));
    }
    errors.push_back(worst);
  }
  // measured: 0.192, 0.0723, 0.0333 m/s^2 (orders 1.41, 1.12; d_hat is up to 1.7 m/s^2)
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log2(errors[k - 1] / errors[k]);
    EXPECT_GT(order, 0.9) << fmt::format("errors {}", fmt::join(errors, ", "));
    EXPECT_LT(order, 2.0) << fmt::format("errors {}", fmt::join(errors, ", "));
  }
  EXPECT_LT(errors.back(), 0.05);
}

/// What a deployed run must show with the exact state.
struct Expected {
  const char* file;
  const char* window;
  double rms_zs_ddot;     ///< m/s^2, measured (10 % tolerance)
  double rms_psi_ddot;    ///< rad/s^2, measured (10 % tolerance)
  double actuator_Hz{0};  ///< 0: the file's chain; else this bandwidth, gains by ForActuators
  double period_s{0};     ///< 0: the file's; else this control period
  double saturated_s{0};  ///< seconds of saturation allowed besides start-up and fault edges
};

void PrintTo(const Expected& e, std::ostream* os) {
  *os << e.file << " " << e.actuator_Hz << " Hz " << e.period_s << " s";
}

class DeployedExactState : public ::testing::TestWithParam<Expected> {};

TEST_P(DeployedExactState, HoldsTheEnvelopeWithoutLiftOffOrEndStop) {
  const Expected& x = GetParam();
  Scenario s = LoadScenarioFile(kDeployment + x.file);
  s.controller.kind = ControllerKind::kAfppfFtc;
  s.sensors.feedback = Feedback::kState;
  if (x.actuator_Hz > 0.0) s.actuators.bandwidth_Hz = x.actuator_Hz;
  if (x.period_s > 0.0) s.simulation.control_period_s = x.period_s;
  s = WithFtcForItsChain(std::move(s));
  CaseOptions keep;
  keep.keep_trajectory = true;
  const CaseRun run = RunCase(s, keep);
  ASSERT_TRUE(run.status.ok()) << run.status.message;
  EXPECT_TRUE(run.report.envelope_exits.empty())
      << run.report.envelope_exits.size() << " exits, the first at "
      << run.report.envelope_exits.front().start_s << " s";
  const auto w = std::find_if(run.report.windows.begin(), run.report.windows.end(),
                              [&](const WindowMetrics& m) { return m.window.name == x.window; });
  ASSERT_NE(w, run.report.windows.end());
  EXPECT_NEAR(w->rms_zs_ddot_m_per_s2, x.rms_zs_ddot, 0.1 * x.rms_zs_ddot);
  EXPECT_NEAR(w->rms_pitch_ddot_rad_per_s2, x.rms_psi_ddot, 0.1 * x.rms_psi_ddot);
  EXPECT_LT(w->peak_abs_rsd_front, 1.0);
  EXPECT_LT(w->peak_abs_rsd_rear, 1.0);
  // the actuators saturate only in the start-up transient (the paper's road starts at
  // 2.5 m/s) and in the 50 ms after a fault's edge: the instants where the force asked for jumps
  std::vector<double> edges;
  for (const auto* windows : {&s.faults.heave, &s.faults.pitch, &s.faults.front, &s.faults.rear}) {
    for (const FaultWindow& f : *windows) {
      edges.push_back(f.start_s);
      edges.push_back(f.end_s);
    }
  }
  const auto after_an_edge = [&](double t) {
    return std::any_of(edges.begin(), edges.end(),
                       [t](double e) { return t >= e && t < e + 0.05; });
  };
  int airborne_late = 0;
  int on_stop = 0;
  int saturated = 0;
  for (const Sample& sample : run.trajectory.samples) {
    if (sample.t_s >= 2.0 && (sample.airborne_front || sample.airborne_rear)) ++airborne_late;
    if (sample.stop_front_N != 0.0 || sample.stop_rear_N != 0.0) ++on_stop;
    if ((sample.saturated_front || sample.saturated_rear) && sample.t_s >= 0.5 &&
        !after_an_edge(sample.t_s)) {
      ++saturated;
    }
  }
  EXPECT_EQ(airborne_late, 0);
  EXPECT_EQ(on_stop, 0);
  EXPECT_LE(saturated * s.simulation.log_period_s, x.saturated_s + 1e-9);
}

// Measured 2026-12-17 (docs/ftc-design.md, section 7); the default design diverges on the paper
// and ISO cases of this chain (docs/deployment.md).
INSTANTIATE_TEST_SUITE_P(
    ShippedAndOtherChains, DeployedExactState,
    ::testing::Values(Expected{"paper.toml", "5.5-10s", 0.1067, 1.491},
                      Expected{"bump.toml", "0-5s", 0.009361, 0.02499},
                      Expected{"iso8608_c_72kmh_front_fault.toml", "0-15s", 0.09006, 0.1990},
                      Expected{"paper.toml", "5.5-10s", 0.1613, 2.874, 20.0, 0.0, 0.025},
                      Expected{"paper.toml", "5.5-10s", 0.1087, 1.464, 0.0, 2e-3},
                      Expected{"iso8608_c_72kmh_front_fault.toml", "0-15s", 0.1013, 0.2289, 20.0}));

}  // namespace
}  // namespace suspsim

namespace suspsim {
namespace {

/// What the deployment chain's targets need of one run.
struct Ride {
  std::vector<WindowMetrics> windows;
  std::vector<EnvelopeEpisode> exits;
  std::vector<SaturationEpisode> saturation;  ///< the chain's actuators have a force limit
  int airborne_after_2s{0};                   ///< samples with a wheel off the road after 2 s
  int on_stop{0};                             ///< samples with an end stop in contact
  double peak_rsd{0.0};                       ///< max |RSD| of both axles over the run
  double peak_rtf_after_2s{0.0};
};

/// The run of `kind` on `s` (its fault on or off), with the steady faulty window (from 0.5 s
/// after the fault's onset to its end) added to the scenario's windows when it has a fault.
Ride RideOf(Scenario s, ControllerKind kind, bool fault) {
  s.controller.kind = kind;
  for (const auto* windows : {&s.faults.heave, &s.faults.front}) {
    if (!windows->empty()) {
      s.metric_windows.push_back(
          TimeWindow{"steady faulty", windows->front().start_s + 0.5, windows->front().end_s});
      break;
    }
  }
  if (!fault) s.faults = {};
  CaseOptions keep;
  keep.keep_trajectory = true;
  const CaseRun run = RunCase(s, keep);
  EXPECT_TRUE(run.status.ok()) << run.status.message;
  EXPECT_TRUE(run.report.saturation_episodes.has_value());
  Ride r{.windows = run.report.windows,
         .exits = run.report.envelope_exits,
         .saturation = run.report.saturation_episodes.value_or(std::vector<SaturationEpisode>{})};
  for (const Sample& sample : run.trajectory.samples) {
    r.peak_rsd =
        std::max({r.peak_rsd, std::abs(sample.out.rsd_front), std::abs(sample.out.rsd_rear)});
    if (sample.stop_front_N != 0.0 || sample.stop_rear_N != 0.0) ++r.on_stop;
    if (sample.t_s < 2.0) continue;
    if (sample.airborne_front || sample.airborne_rear) ++r.airborne_after_2s;
    r.peak_rtf_after_2s = std::max(
        {r.peak_rtf_after_2s, std::abs(sample.out.rtf_front), std::abs(sample.out.rtf_rear)});
  }
  return r;
}

/// A deployment chain: the shipped one, or one with another actuator or control period (the
/// design re-derived by ForActuators), and the steady-faulty ratios to B measured on the ISO
/// case, where the 68.1 % target is not met.
struct Chain {
  const char* name;
  double actuator_Hz;  ///< 0: the file's
  double period_s;     ///< 0: the file's
  double iso_heave_ratio;
  double iso_pitch_ratio;
};

void PrintTo(const Chain& c, std::ostream* os) { *os << c.name; }

Scenario InChain(Scenario s, const Chain& chain) {
  if (chain.actuator_Hz > 0.0) s.actuators.bandwidth_Hz = chain.actuator_Hz;
  if (chain.period_s > 0.0) s.simulation.control_period_s = chain.period_s;
  return WithFtcForItsChain(std::move(s));
}

class DeployedEstimated : public ::testing::TestWithParam<Chain> {};

// The full deployment chain (the Kalman estimate): every controller in the same chain, B the
// best of backstepping, back-ppf and afppf per metric and window; the three shipped cases, fault
// on and off: 24 runs of up to 15 s.
TEST_P(DeployedEstimated, NoWorseThanTheBestBaselineAndThePapersTargetOnItsCase) {
  const Chain& chain = GetParam();
  for (const char* file : {"paper.toml", "bump.toml", "iso8608_c_72kmh_front_fault.toml"}) {
    const Scenario base = InChain(LoadScenarioFile(kDeployment + file), chain);
    const bool iso = std::string_view(file).starts_with("iso");
    for (const bool fault : {true, false}) {
      SCOPED_TRACE(fmt::format("{}, fault {}", file, fault ? "on" : "off"));
      std::vector<Ride> baselines;
      for (const ControllerKind kind : {ControllerKind::kBackstepping,
                                        ControllerKind::kBacksteppingPpf, ControllerKind::kAfppf}) {
        baselines.push_back(RideOf(base, kind, fault));
      }
      const Ride ftc = RideOf(base, ControllerKind::kAfppfFtc, fault);
      ASSERT_FALSE(ftc.windows.empty());
      for (std::size_t i = 0; i < ftc.windows.size(); ++i) {
        double b_rms = INFINITY;
        double b_wk = INFINITY;
        double b_pitch = INFINITY;
        for (const Ride& b : baselines) {
          b_rms = std::min(b_rms, b.windows[i].rms_zs_ddot_m_per_s2);
          b_wk = std::min(b_wk, b.windows[i].wk_rms_zs_ddot_m_per_s2);
          b_pitch = std::min(b_pitch, b.windows[i].rms_pitch_ddot_rad_per_s2);
        }
        const WindowMetrics& m = ftc.windows[i];
        SCOPED_TRACE(m.window.name);
        EXPECT_LE(m.rms_zs_ddot_m_per_s2, b_rms);
        EXPECT_LE(m.wk_rms_zs_ddot_m_per_s2, b_wk);
        if (fault && m.window.name == "steady faulty") {
          const double heave = m.rms_zs_ddot_m_per_s2 / b_rms;
          const double pitch = m.rms_pitch_ddot_rad_per_s2 / b_pitch;
          if (!iso) {  // the paper's case (the bump has no fault schedule, so no such window)
            EXPECT_LE(heave, 0.319);
            EXPECT_LE(pitch, 0.319);
          } else {  // not met: the measured ratios, so that a change is seen
            EXPECT_NEAR(heave, chain.iso_heave_ratio, 0.05);
            EXPECT_NEAR(pitch, chain.iso_pitch_ratio, 0.05);
          }
        }
      }
      EXPECT_EQ(ftc.airborne_after_2s, 0);
      EXPECT_EQ(ftc.on_stop, 0);
      EXPECT_LT(ftc.peak_rsd, 1.0);
      EXPECT_LT(ftc.peak_rtf_after_2s, 1.0);
      // The target is no exit outside the saturation episodes. Not met: slow drifts of the
      // absolute heave, which the sensors cannot see (measured 1 to 5 episodes, worst 1.4 to
      // 8.7 times the bound), and none of them begun in or just after a saturation episode: the
      // exits are all outside (a change that moved one into an episode is seen here); bounded
      // so that a change is seen.
      EXPECT_EQ(ExitsOutsideSaturation(ftc.exits, ftc.saturation), ftc.exits.size());
      EXPECT_LE(ftc.exits.size(), 6u);
      for (const EnvelopeEpisode& e : ftc.exits) {
        EXPECT_EQ(e.channel, "heave");
        EXPECT_LE(e.worst_ratio, 10.0);
      }
    }
  }
}

// Measured 2026-12-17 (docs/ftc-design.md, section 7).
INSTANTIATE_TEST_SUITE_P(ShippedAndOtherChains, DeployedEstimated,
                         ::testing::Values(Chain{"shipped", 0.0, 0.0, 0.456, 0.599},
                                           Chain{"actuator_20Hz", 20.0, 0.0, 0.334, 0.450},
                                           Chain{"control_500Hz", 0.0, 2e-3, 0.345, 0.394}));

}  // namespace
}  // namespace suspsim
