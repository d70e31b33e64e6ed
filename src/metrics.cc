#include "suspsim/metrics.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "suspsim/comfort.h"

namespace suspsim {
namespace {

/// Running RMS and peak of |v|.
struct Accumulator {
  double sum_sq{0.0};
  double peak{0.0};
  void Add(double v) noexcept {
    sum_sq += v * v;
    peak = std::max(peak, std::abs(v));
  }
  double Rms(int n) const noexcept { return n > 0 ? std::sqrt(sum_sq / n) : 0.0; }
};

/// The Wk-weighted heave and We-weighted pitch accelerations of the whole trajectory (filters
/// from t = 0), or empty when the sample rate is too low for the weighting.
struct WeightedSignals {
  std::vector<double> wk;
  std::vector<double> we;
};

double SamplePeriod(const Trajectory& trajectory) noexcept {
  const auto& samples = trajectory.samples;
  return samples.size() > 1 ? samples[1].t_s - samples[0].t_s : 0.0;
}

WeightedSignals WeightAccelerations(const Trajectory& trajectory) {
  WeightedSignals w;
  const auto& samples = trajectory.samples;
  const double dt = SamplePeriod(trajectory);
  // Comfort weighting needs a uniform sample rate of at least 250 Hz (ISO 2631-1).
  if (samples.size() > 1 && dt > 0.0 && dt <= 1.0 / kMinWeightingSampleRate_Hz) {
    std::vector<double> heave(samples.size()), pitch_acc_raw(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      heave[i] = samples[i].zs_ddot_m_per_s2;
      pitch_acc_raw[i] = samples[i].pitch_ddot_rad_per_s2;
    }
    w.wk = ApplyWeighting(Iso2631Weighting::kWk, dt, heave);
    w.we = ApplyWeighting(Iso2631Weighting::kWe, dt, pitch_acc_raw);
  }
  return w;
}

WindowMetrics MetricsOfWindow(const Trajectory& trajectory, const TimeWindow& window,
                              const WeightedSignals& weighted) {
  WindowMetrics m;
  m.window = window;
  Accumulator zs, pitch, zs_acc, pitch_acc, rsd_f, rsd_r, rtf, rtf_f, rtf_r, fv, fpsi, fuf, fur;
  const double tol = 1e-9 * std::max(1.0, std::abs(window.end_s));
  const double dt = SamplePeriod(trajectory);
  const auto& samples = trajectory.samples;
  // Half-open [start, end), like the fault windows: a window ending where a fault ends must not
  // take the first post-fault sample (its force step) into the fault's statistics. The horizon's
  // last sample is included when the window ends there.
  const double last_t = samples.empty() ? 0.0 : samples.back().t_s;
  const auto inside = [&](double t) {
    if (t < window.start_s - tol) return false;
    if (t < window.end_s - tol) return true;
    return std::abs(t - window.end_s) <= tol && std::abs(t - last_t) <= tol;
  };
  for (const Sample& s : samples) {
    if (!inside(s.t_s)) continue;
    ++m.num_samples;
    zs.Add(s.x[kZs]);
    pitch.Add(s.x[kPitch]);
    zs_acc.Add(s.zs_ddot_m_per_s2);
    pitch_acc.Add(s.pitch_ddot_rad_per_s2);
    rsd_f.Add(s.out.rsd_front);
    rsd_r.Add(s.out.rsd_rear);
    rtf.Add(s.out.rtf_sum);
    rtf_f.Add(s.out.rtf_front);
    rtf_r.Add(s.out.rtf_rear);
    fv.Add(s.applied.heave_N);
    fpsi.Add(s.applied.pitch_Nm);
    fuf.Add(s.wheels.front_N);
    fur.Add(s.wheels.rear_N);
    // Positive tire force = load taken off the tire: at RTF >= 1 the wheel would lift off.
    if (s.out.rtf_front >= 1.0) m.liftoff_time_front_s += dt;
    if (s.out.rtf_rear >= 1.0) m.liftoff_time_rear_s += dt;
    if (s.saturated_front) m.saturation_time_front_s += dt;
    if (s.saturated_rear) m.saturation_time_rear_s += dt;
  }
  const int n = m.num_samples;
  if (!weighted.wk.empty()) {
    const std::vector<double>& wk = weighted.wk;
    const std::vector<double>& we = weighted.we;
    double sum_wk2 = 0.0, sum_wk4 = 0.0, sum_we2 = 0.0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!inside(samples[i].t_s)) continue;
      sum_wk2 += wk[i] * wk[i];
      sum_wk4 += wk[i] * wk[i] * wk[i] * wk[i];
      sum_we2 += we[i] * we[i];
    }
    if (n > 0) {
      m.wk_rms_zs_ddot_m_per_s2 = std::sqrt(sum_wk2 / n);
      m.we_rms_pitch_ddot_rad_per_s2 = std::sqrt(sum_we2 / n);
      m.vdv_zs_ddot_m_per_s175 = std::pow(sum_wk4 * dt, 0.25);
    }
  }
  m.rms_zs_m = zs.Rms(n);
  m.peak_zs_m = zs.peak;
  m.rms_pitch_rad = pitch.Rms(n);
  m.peak_pitch_rad = pitch.peak;
  m.rms_zs_ddot_m_per_s2 = zs_acc.Rms(n);
  m.peak_zs_ddot_m_per_s2 = zs_acc.peak;
  m.rms_pitch_ddot_rad_per_s2 = pitch_acc.Rms(n);
  m.peak_pitch_ddot_rad_per_s2 = pitch_acc.peak;
  m.peak_abs_rsd_front = rsd_f.peak;
  m.peak_abs_rsd_rear = rsd_r.peak;
  m.peak_abs_rtf_sum = rtf.peak;
  m.peak_abs_rtf_front = rtf_f.peak;
  m.peak_abs_rtf_rear = rtf_r.peak;
  m.rms_heave_force_N = fv.Rms(n);
  m.rms_pitch_moment_Nm = fpsi.Rms(n);
  m.rms_front_force_N = fuf.Rms(n);
  m.rms_rear_force_N = fur.Rms(n);
  return m;
}

}  // namespace

WindowMetrics ComputeWindowMetrics(const Trajectory& trajectory, const TimeWindow& window) {
  return MetricsOfWindow(trajectory, window, WeightAccelerations(trajectory));
}

std::vector<WindowMetrics> ComputeAllWindowMetrics(const Trajectory& trajectory,
                                                   std::span<const TimeWindow> windows) {
  std::vector<WindowMetrics> out;
  if (windows.empty()) return out;
  out.reserve(windows.size());
  const WeightedSignals weighted = WeightAccelerations(trajectory);
  for (const TimeWindow& w : windows) out.push_back(MetricsOfWindow(trajectory, w, weighted));
  return out;
}

std::vector<EnvelopeEpisode> FindEnvelopeExits(const Trajectory& trajectory,
                                               const PerformanceEnvelope& heave,
                                               const PerformanceEnvelope& pitch) {
  std::vector<EnvelopeEpisode> episodes;
  struct Channel {
    const char* name;
    const PerformanceEnvelope* env;
    int index;
    bool open{false};
    EnvelopeEpisode current{};
  };
  Channel channels[] = {{"heave", &heave, kZs}, {"pitch", &pitch, kPitch}};
  for (const Sample& s : trajectory.samples) {
    for (Channel& ch : channels) {
      const double delta = Evaluate(ch.env->delta, s.t_s).delta;
      const double e = s.x[ch.index];
      const double bound = (e >= 0.0 ? ch.env->beta_upper : ch.env->beta_lower) * delta;
      const bool outside = std::abs(e) >= bound;
      if (outside) {
        if (!ch.open) {
          ch.open = true;
          ch.current = EnvelopeEpisode{ch.name, s.t_s, s.t_s, 0.0, 0.0};
        }
        ch.current.end_s = s.t_s;
        ch.current.worst_excess = std::max(ch.current.worst_excess, std::abs(e) - bound);
        ch.current.worst_ratio = std::max(ch.current.worst_ratio, std::abs(e) / bound);
      } else if (ch.open) {
        episodes.push_back(ch.current);
        ch.open = false;
      }
    }
  }
  for (Channel& ch : channels) {
    if (ch.open) episodes.push_back(ch.current);
  }
  std::sort(
      episodes.begin(), episodes.end(),
      [](const EnvelopeEpisode& a, const EnvelopeEpisode& b) { return a.start_s < b.start_s; });
  return episodes;
}

double PercentReduction(double value, double reference) noexcept {
  return reference != 0.0 ? 100.0 * (1.0 - value / reference) : 0.0;
}

}  // namespace suspsim
