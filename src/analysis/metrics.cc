#include "suspsim/analysis/metrics.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "suspsim/analysis/comfort.h"

namespace suspsim {

bool InWindow(const TimeWindow& window, double t_s, bool is_last) noexcept {
  const double tol = 1e-9 * std::max(1.0, std::abs(window.end_s));
  if (t_s < window.start_s - tol) return false;
  if (t_s < window.end_s - tol) return true;
  return is_last && std::abs(t_s - window.end_s) <= tol;
}

WindowMetricsSink::WindowMetricsSink(std::vector<TimeWindow> windows)
    : windows_(std::move(windows)), acc_(windows_.size()) {}

void WindowMetricsSink::Begin(const StreamInfo&) {}

void WindowMetricsSink::Consume(const Sample& s) {
  lookahead_.Push(s, [this](const Sample& x, const Sample* next) { Process(x, next); });
}

void WindowMetricsSink::Process(const Sample& s, const Sample* next) {
  if (!started_) {
    // The sample period, from the first two samples (0 for a run of one sample); comfort
    // weighting needs a uniform rate of at least 250 Hz (ISO 2631-1).
    started_ = true;
    dt_ = next != nullptr ? next->t_s - s.t_s : 0.0;
    if (next != nullptr && dt_ > 0.0 && dt_ <= 1.0 / kMinWeightingSampleRate_Hz) {
      wk_.emplace(Iso2631Weighting::kWk, dt_);
      we_.emplace(Iso2631Weighting::kWe, dt_);
    }
  }
  const bool weighted = wk_.has_value();
  const double wk = weighted ? wk_->Step(s.zs_ddot_m_per_s2) : 0.0;
  const double we = weighted ? we_->Step(s.pitch_ddot_rad_per_s2) : 0.0;
  for (std::size_t i = 0; i < windows_.size(); ++i) {
    // Half-open [start, end), like the fault windows: a window ending where a fault ends must
    // not take the first post-fault sample (its force step) into the fault's statistics.
    if (!InWindow(windows_[i], s.t_s, next == nullptr)) continue;
    Accumulators& a = acc_[i];
    ++a.n;
    a.zs.Add(s.x[kZs]);
    a.pitch.Add(s.x[kPitch]);
    a.zs_acc.Add(s.zs_ddot_m_per_s2);
    a.pitch_acc.Add(s.pitch_ddot_rad_per_s2);
    a.rsd_f.Add(s.out.rsd_front);
    a.rsd_r.Add(s.out.rsd_rear);
    a.rtf.Add(s.out.rtf_sum);
    a.rtf_f.Add(s.out.rtf_front);
    a.rtf_r.Add(s.out.rtf_rear);
    a.fv.Add(s.applied.heave_N);
    a.fpsi.Add(s.applied.pitch_Nm);
    a.fuf.Add(s.wheels.front_N);
    a.fur.Add(s.wheels.rear_N);
    // Positive tire force = load taken off the tire: at RTF >= 1 the wheel would lift off.
    if (s.out.rtf_front >= 1.0) a.liftoff_front_s += dt_;
    if (s.out.rtf_rear >= 1.0) a.liftoff_rear_s += dt_;
    if (s.saturated_front) a.saturation_front_s += dt_;
    if (s.saturated_rear) a.saturation_rear_s += dt_;
    if (weighted) {
      a.sum_wk2 += wk * wk;
      a.sum_wk4 += wk * wk * wk * wk;
      a.sum_we2 += we * we;
    }
  }
}

std::vector<WindowMetrics> WindowMetricsSink::Finish() {
  lookahead_.Flush([this](const Sample& x, const Sample* next) { Process(x, next); });
  std::vector<WindowMetrics> out;
  out.reserve(windows_.size());
  for (std::size_t i = 0; i < windows_.size(); ++i) {
    const Accumulators& a = acc_[i];
    WindowMetrics m;
    m.window = windows_[i];
    const int n = m.num_samples = a.n;
    m.rms_zs_m = a.zs.Rms(n);
    m.peak_zs_m = a.zs.peak;
    m.rms_pitch_rad = a.pitch.Rms(n);
    m.peak_pitch_rad = a.pitch.peak;
    m.rms_zs_ddot_m_per_s2 = a.zs_acc.Rms(n);
    m.peak_zs_ddot_m_per_s2 = a.zs_acc.peak;
    m.rms_pitch_ddot_rad_per_s2 = a.pitch_acc.Rms(n);
    m.peak_pitch_ddot_rad_per_s2 = a.pitch_acc.peak;
    m.peak_abs_rsd_front = a.rsd_f.peak;
    m.peak_abs_rsd_rear = a.rsd_r.peak;
    m.peak_abs_rtf_sum = a.rtf.peak;
    m.peak_abs_rtf_front = a.rtf_f.peak;
    m.peak_abs_rtf_rear = a.rtf_r.peak;
    m.liftoff_time_front_s = a.liftoff_front_s;
    m.liftoff_time_rear_s = a.liftoff_rear_s;
    m.rms_heave_force_N = a.fv.Rms(n);
    m.rms_pitch_moment_Nm = a.fpsi.Rms(n);
    m.rms_front_force_N = a.fuf.Rms(n);
    m.rms_rear_force_N = a.fur.Rms(n);
    m.saturation_time_front_s = a.saturation_front_s;
    m.saturation_time_rear_s = a.saturation_rear_s;
    if (wk_.has_value() && n > 0) {
      m.wk_rms_zs_ddot_m_per_s2 = std::sqrt(a.sum_wk2 / n);
      m.we_rms_pitch_ddot_rad_per_s2 = std::sqrt(a.sum_we2 / n);
      m.vdv_zs_ddot_m_per_s175 = std::pow(a.sum_wk4 * dt_, 0.25);
    }
    out.push_back(std::move(m));
  }
  return out;
}

WindowMetrics ComputeWindowMetrics(const Trajectory& trajectory, const TimeWindow& window) {
  return ComputeAllWindowMetrics(trajectory, {&window, 1}).front();
}

std::vector<WindowMetrics> ComputeAllWindowMetrics(const Trajectory& trajectory,
                                                   std::span<const TimeWindow> windows) {
  if (windows.empty()) return {};
  WindowMetricsSink sink({windows.begin(), windows.end()});
  for (const Sample& s : trajectory.samples) sink.Consume(s);
  return sink.Finish();
}

void EnvelopeTracker::Add(double t_s, double e, std::vector<EnvelopeEpisode>& out) {
  const double delta = Evaluate(env_.delta, t_s).delta;
  const double bound = (e >= 0.0 ? env_.beta_upper : env_.beta_lower) * delta;
  const bool outside = std::abs(e) >= bound;
  if (outside) {
    if (!open_) {
      open_ = true;
      current_ = EnvelopeEpisode{channel_, t_s, t_s, 0.0, 0.0};
    }
    current_.end_s = t_s;
    current_.worst_excess = std::max(current_.worst_excess, std::abs(e) - bound);
    current_.worst_ratio = std::max(current_.worst_ratio, std::abs(e) / bound);
  } else if (open_) {
    Close(out);
  }
}

void EnvelopeTracker::Close(std::vector<EnvelopeEpisode>& out) {
  if (open_) out.push_back(current_);
  open_ = false;
}

EnvelopeExitSink::EnvelopeExitSink(const PerformanceEnvelope& heave,
                                   const PerformanceEnvelope& pitch)
    : channels_{{{"heave", heave}, {"pitch", pitch}}} {}

void EnvelopeExitSink::Consume(const Sample& s) {
  channels_[0].Add(s.t_s, s.x[kZs], episodes_);
  channels_[1].Add(s.t_s, s.x[kPitch], episodes_);
}

std::vector<EnvelopeEpisode> EnvelopeExitSink::Finish() {
  for (EnvelopeTracker& ch : channels_) ch.Close(episodes_);
  std::sort(
      episodes_.begin(), episodes_.end(),
      [](const EnvelopeEpisode& a, const EnvelopeEpisode& b) { return a.start_s < b.start_s; });
  return std::move(episodes_);
}

std::vector<EnvelopeEpisode> FindEnvelopeExits(const Trajectory& trajectory,
                                               const PerformanceEnvelope& heave,
                                               const PerformanceEnvelope& pitch) {
  EnvelopeExitSink sink(heave, pitch);
  for (const Sample& s : trajectory.samples) sink.Consume(s);
  return sink.Finish();
}

void EstimationErrorSink::Consume(const Sample& s) {
  for (std::size_t i = 0; i < kNumHalfCarStates; ++i) {
    const double e = s.given[i] - s.x[i];
    sum_sq_[i] += e * e;
    max_abs_[i] = std::max(max_abs_[i], std::abs(e));
  }
  ++n_;
}

EstimationErrors EstimationErrorSink::Finish() const {
  EstimationErrors out;
  out.samples = n_;
  out.max_abs = max_abs_;
  for (std::size_t i = 0; i < kNumHalfCarStates; ++i) {
    out.rms[i] = n_ > 0 ? std::sqrt(sum_sq_[i] / static_cast<double>(n_)) : 0.0;
  }
  return out;
}

void PlantEventSink::Consume(const Sample& s) {
  const auto wheel = [this](WheelEvents& w, bool airborne, bool& was_airborne, double stop_N) {
    if (airborne) {
      w.airborne_time_s += dt_;
      if (!was_airborne) ++w.liftoff_episodes;
    }
    was_airborne = airborne;
    if (stop_N != 0.0) {
      w.stop_time_s += dt_;
      w.peak_stop_force_N = std::max(w.peak_stop_force_N, std::abs(stop_N));
    }
  };
  wheel(events_.front, s.airborne_front, was_airborne_front_, s.stop_front_N);
  wheel(events_.rear, s.airborne_rear, was_airborne_rear_, s.stop_rear_N);
}

double PercentReduction(double value, double reference) noexcept {
  return reference != 0.0 ? 100.0 * (1.0 - value / reference) : 0.0;
}

}  // namespace suspsim
