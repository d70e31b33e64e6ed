#include "suspsim/output.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

namespace suspsim {

std::vector<std::string> TrajectoryColumns() {
  return {"t_s",
          "z_s_m",
          "z_s_dot_m_per_s",
          "psi_rad",
          "psi_dot_rad_per_s",
          "z_uf_m",
          "z_uf_dot_m_per_s",
          "z_ur_m",
          "z_ur_dot_m_per_s",
          "z_s_ddot_m_per_s2",
          "psi_ddot_rad_per_s2",
          "Fv_cmd_N",
          "Fpsi_cmd_Nm",
          "Fv_N",
          "Fpsi_Nm",
          "Fuf_N",
          "Fur_N",
          "z_rf_m",
          "z_rr_m",
          "z_rf_dot_m_per_s",
          "z_rr_dot_m_per_s",
          "defl_f_m",
          "defl_r_m",
          "rsd_f",
          "rsd_r",
          "tire_f_N",
          "tire_r_N",
          "rtf",
          "rtf_f",
          "rtf_r",
          "bound_heave_m",
          "bound_pitch_rad",
          "clamped_heave",
          "clamped_pitch",
          "Fuf_cmd_N",
          "Fur_cmd_N",
          "saturated_f",
          "saturated_r"};
}

std::array<double, kNumTrajectoryColumns> TrajectoryRow(const Sample& s,
                                                        const PerformanceEnvelope& heave,
                                                        const PerformanceEnvelope& pitch) {
  auto flag = [](bool b) { return b ? 1.0 : 0.0; };
  return {s.t_s,
          s.x[0],
          s.x[1],
          s.x[2],
          s.x[3],
          s.x[4],
          s.x[5],
          s.x[6],
          s.x[7],
          s.zs_ddot_m_per_s2,
          s.pitch_ddot_rad_per_s2,
          s.commanded.heave_N,
          s.commanded.pitch_Nm,
          s.applied.heave_N,
          s.applied.pitch_Nm,
          s.wheels.front_N,
          s.wheels.rear_N,
          s.road.z_front_m,
          s.road.z_rear_m,
          s.road.zdot_front_m_per_s,
          s.road.zdot_rear_m_per_s,
          s.out.suspension.deflection_front_m,
          s.out.suspension.deflection_rear_m,
          s.out.rsd_front,
          s.out.rsd_rear,
          s.out.tire_front_N,
          s.out.tire_rear_N,
          s.out.rtf_sum,
          s.out.rtf_front,
          s.out.rtf_rear,
          heave.beta_upper * Evaluate(heave.delta, s.t_s).delta,
          pitch.beta_upper * Evaluate(pitch.delta, s.t_s).delta,
          flag(s.clamped_heave),
          flag(s.clamped_pitch),
          s.wheel_commands.front_N,
          s.wheel_commands.rear_N,
          flag(s.saturated_front),
          flag(s.saturated_rear)};
}

std::string TrajectoryCsv(const Trajectory& trajectory, const PerformanceEnvelope& heave,
                          const PerformanceEnvelope& pitch) {
  fmt::memory_buffer buf;
  const auto columns = TrajectoryColumns();
  fmt::format_to(std::back_inserter(buf), "{}", fmt::join(columns, ","));
  for (const auto& name : trajectory.signal_names)
    fmt::format_to(std::back_inserter(buf), ",{}", name);
  buf.push_back('\n');
  const std::size_t num_signals = trajectory.signal_names.size();
  for (const Sample& s : trajectory.samples) {
    const auto values = TrajectoryRow(s, heave, pitch);
    fmt::format_to(std::back_inserter(buf), "{:.10g}", fmt::join(values, ","));
    for (std::size_t i = 0; i < num_signals; ++i) {
      fmt::format_to(std::back_inserter(buf), ",{:.10g}", s.signals[i]);
    }
    buf.push_back('\n');
  }
  return fmt::to_string(buf);
}

RunReport MakeRunReport(const SimulationResult& result, const std::vector<TimeWindow>& windows,
                        const PerformanceEnvelope& heave, const PerformanceEnvelope& pitch) {
  RunReport r;
  r.status = result.status;
  r.windows = ComputeAllWindowMetrics(result.trajectory, windows);  // comfort filters run once
  r.envelope_exits = FindEnvelopeExits(result.trajectory, heave, pitch);
  return r;
}

std::vector<std::pair<std::string_view, double>> MetricFields(const WindowMetrics& m) {
  return {{"rms_zs_m", m.rms_zs_m},
          {"peak_zs_m", m.peak_zs_m},
          {"rms_pitch_rad", m.rms_pitch_rad},
          {"peak_pitch_rad", m.peak_pitch_rad},
          {"rms_zs_ddot_m_per_s2", m.rms_zs_ddot_m_per_s2},
          {"peak_zs_ddot_m_per_s2", m.peak_zs_ddot_m_per_s2},
          {"rms_pitch_ddot_rad_per_s2", m.rms_pitch_ddot_rad_per_s2},
          {"peak_pitch_ddot_rad_per_s2", m.peak_pitch_ddot_rad_per_s2},
          {"peak_abs_rsd_front", m.peak_abs_rsd_front},
          {"peak_abs_rsd_rear", m.peak_abs_rsd_rear},
          {"peak_abs_rtf_sum", m.peak_abs_rtf_sum},
          {"peak_abs_rtf_front", m.peak_abs_rtf_front},
          {"peak_abs_rtf_rear", m.peak_abs_rtf_rear},
          {"liftoff_time_front_s", m.liftoff_time_front_s},
          {"liftoff_time_rear_s", m.liftoff_time_rear_s},
          {"rms_heave_force_N", m.rms_heave_force_N},
          {"rms_pitch_moment_Nm", m.rms_pitch_moment_Nm},
          {"rms_front_force_N", m.rms_front_force_N},
          {"rms_rear_force_N", m.rms_rear_force_N},
          {"saturation_time_front_s", m.saturation_time_front_s},
          {"saturation_time_rear_s", m.saturation_time_rear_s},
          {"wk_rms_zs_ddot_m_per_s2", m.wk_rms_zs_ddot_m_per_s2},
          {"vdv_zs_ddot_m_per_s175", m.vdv_zs_ddot_m_per_s175},
          {"we_rms_pitch_ddot_rad_per_s2", m.we_rms_pitch_ddot_rad_per_s2}};
}

std::string RunSummaryJson(const RunReport& r) {
  nlohmann::ordered_json j;
  j["scenario"] = r.scenario;
  j["controller"] = r.controller;
  j["fault"] = r.fault_enabled;
  j["status"] = {{"reason", std::string(TerminationName(r.status.reason))},
                 {"ok", r.status.ok()},
                 {"t_s", r.status.t_s},
                 {"message", r.status.message},
                 {"steps", r.status.steps},
                 {"rhs_evaluations", r.status.rhs_evaluations}};
  j["wall_time_s"] = r.wall_time_s;
  auto& windows = j["metrics"];
  windows = nlohmann::ordered_json::array();
  for (const WindowMetrics& m : r.windows) {
    nlohmann::ordered_json w;
    w["window"] = m.window.name;
    w["start_s"] = m.window.start_s;
    w["end_s"] = m.window.end_s;
    w["num_samples"] = m.num_samples;
    for (const auto& [name, value] : MetricFields(m)) w[std::string(name)] = value;
    windows.push_back(w);
  }
  auto& exits = j["envelope_exits"];
  exits = nlohmann::ordered_json::array();
  for (const EnvelopeEpisode& e : r.envelope_exits) {
    exits.push_back({{"channel", e.channel},
                     {"start_s", e.start_s},
                     {"end_s", e.end_s},
                     {"worst_excess", e.worst_excess},
                     {"worst_ratio", e.worst_ratio}});
  }
  if (!r.provenance.empty()) {
    auto& prov = j["provenance"];
    prov = nlohmann::ordered_json::object();
    for (const auto& [key, source] : r.provenance) prov[key] = source;
  }
  if (!r.scenario_toml.empty()) j["scenario_toml"] = r.scenario_toml;
  return j.dump(2) + "\n";
}

void WriteFileAtomically(const std::filesystem::path& path, std::string_view content) {
  std::filesystem::path tmp = path;
  tmp += fmt::format(".tmp{}", static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", tmp.string()));
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error(fmt::format("{}: write failed", tmp.string()));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(fmt::format("{}: cannot rename into place", path.string()));
  }
}

}  // namespace suspsim
