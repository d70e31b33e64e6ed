// Tests of the window metrics and the envelope check on synthetic trajectories whose answers
// are known in closed form.
#include "suspsim/analysis/metrics.h"

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace suspsim {
namespace {

constexpr double kPi = std::numbers::pi;

/// Samples at t = k dt, k = 0..n, filled by `fill(sample, k)`.
Trajectory MakeTrajectory(int n, double dt, const std::function<void(Sample&, int)>& fill) {
  Trajectory tr;
  for (int k = 0; k <= n; ++k) {
    Sample s;
    s.t_s = static_cast<double>(k) * dt;
    fill(s, k);
    tr.samples.push_back(s);
  }
  return tr;
}

TEST(MetricsTest, RmsAndPeakOfSinusoids) {
  const double a = 0.03;  // m
  const double b = 0.01;  // rad
  const double w = 2.0 * kPi * 5.0;
  const Trajectory tr = MakeTrajectory(10000, 1e-4, [&](Sample& s, int) {
    s.x[kZs] = a * std::sin(w * s.t_s);
    s.x[kPitch] = b * std::cos(w * s.t_s);
    s.zs_ddot_m_per_s2 = -a * w * w * std::sin(w * s.t_s);
    s.pitch_ddot_rad_per_s2 = -b * w * w * std::cos(w * s.t_s);
    s.applied = {-250.0, 40.0};
    s.wheels = {100.0, -300.0};
    s.out.rsd_front = -0.4 * std::sin(w * s.t_s);
    s.out.rtf_rear = 0.7 * std::cos(w * s.t_s);
  });
  const WindowMetrics m = ComputeWindowMetrics(tr, {"all", 0.0, 1.0});
  EXPECT_EQ(m.window.name, "all");
  EXPECT_EQ(m.num_samples, 10001);
  EXPECT_NEAR(m.rms_zs_m, a / std::sqrt(2.0), 1e-4 * a / std::sqrt(2.0));
  EXPECT_NEAR(m.rms_pitch_rad, b / std::sqrt(2.0), 1e-4 * b / std::sqrt(2.0));
  EXPECT_NEAR(m.rms_zs_ddot_m_per_s2, a * w * w / std::sqrt(2.0), 1e-4 * a * w * w);
  EXPECT_NEAR(m.rms_pitch_ddot_rad_per_s2, b * w * w / std::sqrt(2.0), 1e-4 * b * w * w);
  EXPECT_NEAR(m.peak_zs_m, a, 1e-12);  // t = 0.05 s is sampled
  EXPECT_NEAR(m.peak_pitch_rad, b, 1e-12);
  EXPECT_NEAR(m.peak_zs_ddot_m_per_s2, a * w * w, 1e-9);
  EXPECT_NEAR(m.peak_abs_rsd_front, 0.4, 1e-12);  // peaks are of absolute values
  EXPECT_NEAR(m.peak_abs_rtf_rear, 0.7, 1e-12);
  EXPECT_EQ(m.peak_abs_rsd_rear, 0.0);
  EXPECT_NEAR(m.rms_heave_force_N, 250.0, 1e-9);
  EXPECT_NEAR(m.rms_pitch_moment_Nm, 40.0, 1e-9);
  EXPECT_NEAR(m.rms_front_force_N, 100.0, 1e-9);
  EXPECT_NEAR(m.rms_rear_force_N, 300.0, 1e-9);
  EXPECT_EQ(m.liftoff_time_front_s, 0.0);
  EXPECT_EQ(m.liftoff_time_rear_s, 0.0);
}

TEST(MetricsTest, WindowsAreHalfOpenExceptAtTheHorizon) {
  // z_s = t on a 1 ms grid: samples 0.000 ... 2.000 s.
  const Trajectory tr = MakeTrajectory(2000, 1e-3, [](Sample& s, int) { s.x[kZs] = s.t_s; });
  const WindowMetrics m = ComputeWindowMetrics(tr, {"0.5-1s", 0.5, 1.0});
  EXPECT_EQ(m.num_samples, 500);  // 0.500, 0.501, ..., 0.999: [start, end)
  double sum_sq = 0.0;
  for (int k = 500; k < 1000; ++k) sum_sq += std::pow(k * 1e-3, 2);
  EXPECT_NEAR(m.rms_zs_m, std::sqrt(sum_sq / 500.0), 1e-12);
  EXPECT_NEAR(m.peak_zs_m, 0.999, 1e-12);  // the sample at 1.000 belongs to the next window

  // A window ending at the horizon takes its last sample: 1.500 ... 2.000.
  const WindowMetrics late = ComputeWindowMetrics(tr, {"1.5-2s", 1.5, 2.0});
  EXPECT_EQ(late.num_samples, 501);
  EXPECT_NEAR(late.peak_zs_m, 2.0, 1e-12);

  const WindowMetrics none = ComputeWindowMetrics(tr, {"after", 3.0, 4.0});
  EXPECT_EQ(none.num_samples, 0);
  EXPECT_EQ(none.rms_zs_m, 0.0);
  EXPECT_EQ(none.peak_zs_m, 0.0);
}

TEST(MetricsTest, LiftoffTimeCountsSamplesAtOrAboveOne) {
  // RTF_front >= 1 on samples 300..399 (100 samples, 0.1 s), RTF_rear on 0..9 only.
  const Trajectory tr = MakeTrajectory(1000, 1e-3, [](Sample& s, int k) {
    s.out.rtf_front = (k >= 300 && k < 400) ? 1.0 + 0.001 * (k - 300) : 0.5;
    s.out.rtf_rear = k < 10 ? 1.2 : -3.0;
  });
  const WindowMetrics m = ComputeWindowMetrics(tr, {"all", 0.0, 1.0});
  EXPECT_NEAR(m.liftoff_time_front_s, 0.1, 1e-12);
  EXPECT_NEAR(m.liftoff_time_rear_s, 0.01, 1e-12);
  EXPECT_NEAR(m.peak_abs_rtf_front, 1.099, 1e-12);
  EXPECT_NEAR(m.peak_abs_rtf_rear, 3.0, 1e-12);  // a large negative (extra load) counts too
  const WindowMetrics part = ComputeWindowMetrics(tr, {"0.35-1s", 0.35, 1.0});
  EXPECT_NEAR(part.liftoff_time_front_s, 0.05, 1e-12);  // samples 350..399
  EXPECT_EQ(part.liftoff_time_rear_s, 0.0);
}

/// delta(t) of eq. (15), computed here.
double Delta(double d0, double dinf, double gamma, double t) {
  return (d0 - dinf) * std::exp(-gamma * t) + dinf;
}

TEST(MetricsTest, FindEnvelopeExitsLocatesSyntheticExcursions) {
  const PerformanceEnvelope heave{{0.058, 0.006, 1.2}, 0.98, 0.98, 0.999};
  const PerformanceEnvelope pitch{{kPi / 10.0, kPi / 100.0, 1.2}, 0.98, 0.98, 0.999};
  const auto heave_bound = [](double t) { return 0.98 * Delta(0.058, 0.006, 1.2, t); };
  const auto pitch_bound = [](double t) { return 0.98 * Delta(kPi / 10.0, kPi / 100.0, 1.2, t); };
  // Heave: half the bound, except samples 1000..1100 where |e|/bound = 1.01 + 0.49 sin(...),
  // peaking at 1.5 at t = 1.05 s. Pitch: negative excursion on 2000..2049 at 1.2 times the
  // bound, and one that is still open at the end (2990..3000).
  const Trajectory tr = MakeTrajectory(3000, 1e-3, [&](Sample& s, int k) {
    const double t = s.t_s;
    s.x[kZs] = 0.5 * heave_bound(t);
    if (k >= 1000 && k <= 1100) {
      s.x[kZs] = heave_bound(t) * (1.01 + 0.49 * std::sin(kPi * (k - 1000) / 100.0));
    }
    s.x[kPitch] = -0.3 * pitch_bound(t);
    if ((k >= 2000 && k < 2050) || k >= 2990) s.x[kPitch] = -1.2 * pitch_bound(t);
  });
  const std::vector<EnvelopeEpisode> exits = FindEnvelopeExits(tr, heave, pitch);
  ASSERT_EQ(exits.size(), 3U);

  EXPECT_EQ(exits[0].channel, "heave");
  EXPECT_NEAR(exits[0].start_s, 1.0, 1e-12);
  EXPECT_NEAR(exits[0].end_s, 1.1, 1e-12);
  EXPECT_NEAR(exits[0].worst_ratio, 1.5, 1e-9);
  double worst_excess = 0.0;
  for (int k = 1000; k <= 1100; ++k) {
    const double t = k * 1e-3;
    worst_excess =
        std::max(worst_excess, heave_bound(t) * (0.01 + 0.49 * std::sin(kPi * (k - 1000) / 100.0)));
  }
  EXPECT_NEAR(exits[0].worst_excess, worst_excess, 1e-12);
  // About half the bound at the peak (10.2 mm); slightly earlier, where the bound is larger.
  EXPECT_NEAR(exits[0].worst_excess, 0.5 * heave_bound(1.05), 1e-5);
  EXPECT_GT(exits[0].worst_excess, 0.5 * heave_bound(1.05));

  EXPECT_EQ(exits[1].channel, "pitch");
  EXPECT_NEAR(exits[1].start_s, 2.0, 1e-12);
  EXPECT_NEAR(exits[1].end_s, 2.049, 1e-12);
  EXPECT_NEAR(exits[1].worst_ratio, 1.2, 1e-12);
  EXPECT_NEAR(exits[1].worst_excess, 0.2 * pitch_bound(2.0), 1e-12);  // the bound shrinks

  EXPECT_EQ(exits[2].channel, "pitch");
  EXPECT_NEAR(exits[2].start_s, 2.99, 1e-12);
  EXPECT_NEAR(exits[2].end_s, 3.0, 1e-12);  // open at the end of the trajectory
  EXPECT_NEAR(exits[2].worst_ratio, 1.2, 1e-12);
}

TEST(MetricsTest, FindEnvelopeExitsUsesTheBetaOfTheErrorsSign) {
  // Lower bound 0.5 delta, upper 0.98 delta: -0.6 delta is outside, +0.6 delta is inside.
  const PerformanceEnvelope env{{0.058, 0.006, 1.2}, 0.5, 0.98, 0.999};
  const Trajectory tr = MakeTrajectory(100, 1e-2, [](Sample& s, int k) {
    const double delta = Delta(0.058, 0.006, 1.2, s.t_s);
    s.x[kZs] = (k < 50 ? 0.6 : -0.6) * delta;
  });
  const std::vector<EnvelopeEpisode> exits = FindEnvelopeExits(tr, env, env);
  ASSERT_EQ(exits.size(), 1U);
  EXPECT_EQ(exits[0].channel, "heave");
  EXPECT_NEAR(exits[0].start_s, 0.5, 1e-12);
  EXPECT_NEAR(exits[0].end_s, 1.0, 1e-12);
  EXPECT_NEAR(exits[0].worst_ratio, 1.2, 1e-12);
  // A trajectory inside both envelopes has no exit.
  const Trajectory calm = MakeTrajectory(100, 1e-2, [](Sample& s, int) { s.x[kZs] = 1e-4; });
  EXPECT_TRUE(FindEnvelopeExits(calm, env, env).empty());
}

TEST(MetricsTest, PercentReduction) {
  EXPECT_DOUBLE_EQ(PercentReduction(31.9, 100.0), 68.1);
  EXPECT_DOUBLE_EQ(PercentReduction(0.319, 1.0), 68.1);
  EXPECT_DOUBLE_EQ(PercentReduction(150.0, 100.0), -50.0);
  EXPECT_EQ(PercentReduction(100.0, 100.0), 0.0);
  EXPECT_EQ(PercentReduction(5.0, 0.0), 0.0);  // no reference: defined as 0, not inf/NaN
}

}  // namespace
}  // namespace suspsim
