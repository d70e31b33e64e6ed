#pragma once
/// @file metrics.h
/// The paper's metrics of the half car over named time windows (section 4; errata E6, E7) and
/// the prescribed-performance envelope check, computed as the samples stream by (sinks of
/// trajectory.h), or from a stored trajectory by the same code.

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "suspsim/analysis/comfort.h"
#include "suspsim/analysis/window_stats.h"
#include "suspsim/control/prescribed_performance.h"
#include "suspsim/simulation/trajectory.h"

namespace suspsim {

struct WindowMetrics {
  TimeWindow window;
  int num_samples{0};
  double rms_zs_m{}, peak_zs_m{};                          ///< heave z_s
  double rms_pitch_rad{}, peak_pitch_rad{};                ///< pitch psi
  double rms_zs_ddot_m_per_s2{}, peak_zs_ddot_m_per_s2{};  ///< heave acceleration
  double rms_pitch_ddot_rad_per_s2{}, peak_pitch_ddot_rad_per_s2{};
  double peak_abs_rsd_front{}, peak_abs_rsd_rear{};            ///< against 1 (errata E6)
  double peak_abs_rtf_sum{};                                   ///< eq. (13) as printed
  double peak_abs_rtf_front{}, peak_abs_rtf_rear{};            ///< per wheel (errata E7)
  double liftoff_time_front_s{}, liftoff_time_rear_s{};        ///< time with RTF_wheel >= 1
  double rms_heave_force_N{}, rms_pitch_moment_Nm{};           ///< applied F_v, F_psi
  double rms_front_force_N{}, rms_rear_force_N{};              ///< applied F_uf, F_ur
  double saturation_time_front_s{}, saturation_time_rear_s{};  ///< command beyond the force limit
  /// ISO 2631-1 comfort (comfort.h): Wk-weighted RMS heave acceleration and its vibration dose
  /// value (m/s^1.75), We-weighted RMS pitch acceleration (rad/s^2). The filters run from t = 0
  /// over the whole trajectory; the window selects the samples.
  double wk_rms_zs_ddot_m_per_s2{}, vdv_zs_ddot_m_per_s175{};
  double we_rms_pitch_ddot_rad_per_s2{};
};

/// The one list of WindowMetrics' values, in order, with the names the summaries, the sweep's
/// runs.csv, Python and the C interface use: v(name, field) for each (m const or not).
template <class M, class V>
void VisitMetricFields(M& m, V&& v) {
  v("rms_zs_m", m.rms_zs_m);
  v("peak_zs_m", m.peak_zs_m);
  v("rms_pitch_rad", m.rms_pitch_rad);
  v("peak_pitch_rad", m.peak_pitch_rad);
  v("rms_zs_ddot_m_per_s2", m.rms_zs_ddot_m_per_s2);
  v("peak_zs_ddot_m_per_s2", m.peak_zs_ddot_m_per_s2);
  v("rms_pitch_ddot_rad_per_s2", m.rms_pitch_ddot_rad_per_s2);
  v("peak_pitch_ddot_rad_per_s2", m.peak_pitch_ddot_rad_per_s2);
  v("peak_abs_rsd_front", m.peak_abs_rsd_front);
  v("peak_abs_rsd_rear", m.peak_abs_rsd_rear);
  v("peak_abs_rtf_sum", m.peak_abs_rtf_sum);
  v("peak_abs_rtf_front", m.peak_abs_rtf_front);
  v("peak_abs_rtf_rear", m.peak_abs_rtf_rear);
  v("liftoff_time_front_s", m.liftoff_time_front_s);
  v("liftoff_time_rear_s", m.liftoff_time_rear_s);
  v("rms_heave_force_N", m.rms_heave_force_N);
  v("rms_pitch_moment_Nm", m.rms_pitch_moment_Nm);
  v("rms_front_force_N", m.rms_front_force_N);
  v("rms_rear_force_N", m.rms_rear_force_N);
  v("saturation_time_front_s", m.saturation_time_front_s);
  v("saturation_time_rear_s", m.saturation_time_rear_s);
  v("wk_rms_zs_ddot_m_per_s2", m.wk_rms_zs_ddot_m_per_s2);
  v("vdv_zs_ddot_m_per_s175", m.vdv_zs_ddot_m_per_s175);
  v("we_rms_pitch_ddot_rad_per_s2", m.we_rms_pitch_ddot_rad_per_s2);
}

/// Streams the metrics of every window. Peaks are of absolute values; times (lift-off,
/// saturation) are the sample period for each sample in the condition; the comfort filters run
/// from the first sample over the whole stream (at a sample period of at most 4 ms), each
/// window selecting its samples.
class WindowMetricsSink final : public SampleSink {
 public:
  explicit WindowMetricsSink(std::vector<TimeWindow> windows);
  void Begin(const StreamInfo& info) override;
  void Consume(const Sample& s) override;
  /// Takes in the last sample and returns the metrics of every window, in order. Call once.
  std::vector<WindowMetrics> Finish();

 private:
  struct Accumulators {
    int n{0};
    RmsPeak zs, pitch, zs_acc, pitch_acc, rsd_f, rsd_r, rtf, rtf_f, rtf_r, fv, fpsi, fuf, fur;
    double liftoff_front_s{0.0}, liftoff_rear_s{0.0}, saturation_front_s{0.0},
        saturation_rear_s{0.0};
    double sum_wk2{0.0}, sum_wk4{0.0}, sum_we2{0.0};
  };
  void Process(const Sample& s, const Sample* next);
  std::vector<TimeWindow> windows_;
  std::vector<Accumulators> acc_;
  OneSampleLookahead<Sample> lookahead_;
  bool started_{false};
  double dt_{0.0};
  std::optional<WeightingFilter> wk_;
  std::optional<WeightingFilter> we_;
};

/// Metrics over the samples with start <= t < end (and the last sample when end is there).
WindowMetrics ComputeWindowMetrics(const Trajectory& trajectory, const TimeWindow& window);

/// ComputeWindowMetrics for every window, in order: a WindowMetricsSink fed the trajectory.
std::vector<WindowMetrics> ComputeAllWindowMetrics(const Trajectory& trajectory,
                                                   std::span<const TimeWindow> windows);

/// One excursion of an error to or beyond beta * delta(t) (the transform is undefined there).
struct EnvelopeEpisode {
  std::string channel;    ///< "heave" or "pitch"
  double start_s{};       ///< first sample outside
  double end_s{};         ///< last sample outside
  double worst_excess{};  ///< max of |e| - bound over the episode (m or rad)
  double worst_ratio{};   ///< max of |e| / bound
};

/// The episodes of one channel's error outside its envelope, sample by sample (any model).
class EnvelopeTracker {
 public:
  EnvelopeTracker(std::string channel, const PerformanceEnvelope& envelope)
      : channel_(std::move(channel)), env_(envelope) {}
  /// The error e (m or rad) at t_s; a finished episode goes to `out`.
  void Add(double t_s, double e, std::vector<EnvelopeEpisode>& out);
  /// Closes an open episode into `out`.
  void Close(std::vector<EnvelopeEpisode>& out);

 private:
  std::string channel_;
  PerformanceEnvelope env_;
  bool open_{false};
  EnvelopeEpisode current_{};
};

/// Streams the episodes where e <= -beta_l delta or e >= beta_u delta (e = z_s for heave, psi
/// for pitch), at output-sample resolution.
class EnvelopeExitSink final : public SampleSink {
 public:
  EnvelopeExitSink(const PerformanceEnvelope& heave, const PerformanceEnvelope& pitch);
  void Begin(const StreamInfo&) override {}
  void Consume(const Sample& s) override;
  /// Closes the open episodes and returns all, sorted by start time. Call once.
  std::vector<EnvelopeEpisode> Finish();

 private:
  std::array<EnvelopeTracker, 2> channels_;
  std::vector<EnvelopeEpisode> episodes_;
};

/// An EnvelopeExitSink fed a stored trajectory.
std::vector<EnvelopeEpisode> FindEnvelopeExits(const Trajectory& trajectory,
                                               const PerformanceEnvelope& heave,
                                               const PerformanceEnvelope& pitch);

/// What the physics of a real car did on one wheel or axle over a run (plant_physics.h).
struct WheelEvents {
  double airborne_time_s{0.0};  ///< the log period for each sample with the wheel off the road
  int liftoff_episodes{0};      ///< times the wheel left the road
  double stop_time_s{0.0};      ///< the log period for each sample on the end stop
  double peak_stop_force_N{0.0};
};
struct PlantEvents {
  WheelEvents front;
  WheelEvents rear;
};

/// Streams PlantEvents.
class PlantEventSink final : public SampleSink {
 public:
  void Begin(const StreamInfo& info) override { dt_ = info.log_period_s; }
  void Consume(const Sample& s) override;
  const PlantEvents& events() const noexcept { return events_; }

 private:
  double dt_{0.0};
  bool was_airborne_front_{false};
  bool was_airborne_rear_{false};
  PlantEvents events_;
};

/// How far the state the controller was given (Sample::given, the Kalman estimate of output
/// feedback) is from the true state, per state over the logged samples: the RMS and the largest
/// absolute error. The estimate is the last control instant's, so at a log period finer than
/// the control period it is up to one period old.
struct EstimationErrors {
  HalfCarState rms{};
  HalfCarState max_abs{};
  long long samples{0};
};

/// Streams EstimationErrors.
class EstimationErrorSink final : public SampleSink {
 public:
  void Begin(const StreamInfo&) override {}
  void Consume(const Sample& s) override;
  EstimationErrors Finish() const;

 private:
  HalfCarState sum_sq_{};
  HalfCarState max_abs_{};
  long long n_{0};
};

/// 100 (1 - value / reference): the percent reduction the paper quotes (68.1 %).
double PercentReduction(double value, double reference) noexcept;

}  // namespace suspsim
