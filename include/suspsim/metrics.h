#pragma once
/// @file metrics.h
/// The paper's metrics over named time windows (section 4; errata E6, E7) and the
/// prescribed-performance envelope check.

#include <span>
#include <string>
#include <vector>

#include "suspsim/prescribed_performance.h"
#include "suspsim/trajectory.h"

namespace suspsim {

/// A time window [start, end) over which metrics are taken; the last sample of the horizon is
/// included when the window ends there (so "0-15s" covers all 15001 samples).
struct TimeWindow {
  std::string name;  ///< e.g. "0-15s"
  double start_s{0.0};
  double end_s{0.0};
  bool operator==(const TimeWindow&) const = default;
};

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

/// Metrics over the samples with start <= t < end (and the horizon's last sample when end is
/// the horizon). Peaks are of absolute values.
WindowMetrics ComputeWindowMetrics(const Trajectory& trajectory, const TimeWindow& window);

/// ComputeWindowMetrics for every window, in order, with the same values, but the ISO 2631
/// comfort filters run once over the trajectory instead of once per window (use this for
/// several windows of one run, e.g. in sweeps).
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

/// Episodes where e <= -beta_l delta or e >= beta_u delta, at output-sample resolution.
std::vector<EnvelopeEpisode> FindEnvelopeExits(const Trajectory& trajectory,
                                               const PerformanceEnvelope& heave,
                                               const PerformanceEnvelope& pitch);

/// 100 (1 - value / reference): the percent reduction the paper quotes (68.1 %).
double PercentReduction(double value, double reference) noexcept;

}  // namespace suspsim
