#pragma once
/// @file trajectory_columns.h
/// The one declaration of the half car's trajectory columns, in order, with the unit in each
/// name: the CSV files, the Python arrays and the figures all derive from it.

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "suspsim/base/blocks.h"
#include "suspsim/control/prescribed_performance.h"
#include "suspsim/simulation/trajectory.h"

namespace suspsim {

/// The estimate's columns: "est_" and the state's key.
inline constexpr std::array<std::string_view, kNumHalfCarStates> kEstimateKeys{
    "est_z_s_m",  "est_z_s_dot_m_per_s",  "est_psi_rad", "est_psi_dot_rad_per_s",
    "est_z_uf_m", "est_z_uf_dot_m_per_s", "est_z_ur_m",  "est_z_ur_dot_m_per_s"};

/// The optional groups of columns after the fixed ones.
struct ExtraColumns {
  bool physics{false};   ///< real-car physics: stop forces stop_f_N, stop_r_N, airborne flags
  bool estimate{false};  ///< output feedback: the state the controller was given, est_<state>
};

/// The columns of a half-car trajectory: the fixed ones (VisitFixed), then the controller's
/// signals by the names the run reported (Begin). `bound_heave_m` and `bound_pitch_rad` are the
/// envelope's upper bounds beta_u delta(t); flags are 0 or 1.
class HalfCarColumns {
 public:
  HalfCarColumns(const PerformanceEnvelope& heave, const PerformanceEnvelope& pitch,
                 ExtraColumns extra = {})
      : heave_(heave), pitch_(pitch), extra_(extra) {}

  void Begin(const StreamInfo& info) {
    signal_names_.assign(info.signal_names.begin(), info.signal_names.end());
  }
  void SetSignalNames(std::vector<std::string> names) { signal_names_ = std::move(names); }

  /// Every column: v(name, value).
  template <class V>
  void Visit(const Sample& s, V&& v) const {
    VisitFixed(s, v);
    if (extra_.physics) {
      v("stop_f_N", s.stop_front_N);
      v("stop_r_N", s.stop_rear_N);
      v("airborne_f", s.airborne_front ? 1.0 : 0.0);
      v("airborne_r", s.airborne_rear ? 1.0 : 0.0);
    }
    if (extra_.estimate) {
      for (std::size_t i = 0; i < kNumHalfCarStates; ++i) v(kEstimateKeys[i], s.given[i]);
    }
    for (std::size_t i = 0; i < signal_names_.size(); ++i) v(signal_names_[i], s.signals[i]);
  }

  /// The columns every run has, without the controller's signals.
  template <class V>
  void VisitFixed(const Sample& s, V&& v) const {
    const auto flag = [](bool b) { return b ? 1.0 : 0.0; };
    v("t_s", s.t_s);
    for (std::size_t i = 0; i < kNumHalfCarStates; ++i) v(kStateKeys[i], s.x[i]);
    v("z_s_ddot_m_per_s2", s.zs_ddot_m_per_s2);
    v("psi_ddot_rad_per_s2", s.pitch_ddot_rad_per_s2);
    v("Fv_cmd_N", s.commanded.heave_N);
    v("Fpsi_cmd_Nm", s.commanded.pitch_Nm);
    v("Fv_N", s.applied.heave_N);
    v("Fpsi_Nm", s.applied.pitch_Nm);
    v("Fuf_N", s.wheels.front_N);
    v("Fur_N", s.wheels.rear_N);
    v("z_rf_m", s.road.z_front_m);
    v("z_rr_m", s.road.z_rear_m);
    v("z_rf_dot_m_per_s", s.road.zdot_front_m_per_s);
    v("z_rr_dot_m_per_s", s.road.zdot_rear_m_per_s);
    v("defl_f_m", s.out.suspension.deflection_front_m);
    v("defl_r_m", s.out.suspension.deflection_rear_m);
    v("rsd_f", s.out.rsd_front);
    v("rsd_r", s.out.rsd_rear);
    v("tire_f_N", s.out.tire_front_N);
    v("tire_r_N", s.out.tire_rear_N);
    v("rtf", s.out.rtf_sum);
    v("rtf_f", s.out.rtf_front);
    v("rtf_r", s.out.rtf_rear);
    v("bound_heave_m", heave_.beta_upper * Evaluate(heave_.delta, s.t_s).delta);
    v("bound_pitch_rad", pitch_.beta_upper * Evaluate(pitch_.delta, s.t_s).delta);
    v("clamped_heave", flag(s.clamped_heave));
    v("clamped_pitch", flag(s.clamped_pitch));
    v("Fuf_cmd_N", s.wheel_commands.front_N);
    v("Fur_cmd_N", s.wheel_commands.rear_N);
    v("saturated_f", flag(s.saturated_front));
    v("saturated_r", flag(s.saturated_rear));
  }

 private:
  PerformanceEnvelope heave_;
  PerformanceEnvelope pitch_;
  ExtraColumns extra_;
  std::vector<std::string> signal_names_;
};

}  // namespace suspsim
