#include "suspsim/analysis/column_metrics.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace suspsim {
namespace {

// Columns that are inputs or bookkeeping, not outputs to take statistics of.
bool IsOutput(const std::string& name) {
  return name != "t_s" && name != "saturated" && !name.starts_with("bound_") &&
         !name.starts_with("z_r");
}

// "rtf" -> "", "rtf_fl" -> "_fl": the wheel a lift-off time is of.
std::string WheelSuffix(const std::string& rtf_column) { return rtf_column.substr(3); }

}  // namespace

double ModelWindowMetrics::At(std::string_view name) const {
  for (const auto& [key, value] : values) {
    if (key == name) return value;
  }
  throw std::out_of_range(fmt::format("no metric '{}' in window '{}'", name, window.name));
}

ColumnMetrics::ColumnMetrics(std::vector<TimeWindow> windows, std::vector<std::string> columns)
    : windows_(std::move(windows)), columns_(std::move(columns)) {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    const std::string& name = columns_[i];
    if (IsOutput(name)) stats_.push_back(i);
    if (name == "rtf" || name.starts_with("rtf_")) rtf_.push_back(i);
    if (name == "saturated") saturated_ = i;
    if (name == "z_s_ddot_m_per_s2") {
      weighted_.push_back({i, Iso2631Weighting::kWk, "wk_rms_z_s_ddot_m_per_s2", {}});
    }
    if (name == "theta_ddot_rad_per_s2" || name == "phi_ddot_rad_per_s2") {
      weighted_.push_back({i, Iso2631Weighting::kWe, "we_rms_" + name, {}});
    }
  }
  weighted_values_.assign(weighted_.size(), 0.0);
  acc_.resize(windows_.size());
  for (Accumulators& a : acc_) {
    a.columns.resize(stats_.size());
    a.liftoff_s.assign(rtf_.size(), 0.0);
    a.sum_w2.assign(weighted_.size(), 0.0);
    a.sum_w4.assign(weighted_.size(), 0.0);
  }
}

void ColumnMetrics::Add(std::span<const double> row) {
  if (row.size() != columns_.size()) {
    throw std::invalid_argument(fmt::format("ColumnMetrics: a row of {} values for {} columns",
                                            row.size(), columns_.size()));
  }
  if (has_pending_) Process(pending_, &row[0]);
  pending_.assign(row.begin(), row.end());
  has_pending_ = true;
}

void ColumnMetrics::Process(std::span<const double> row, const double* next_t) {
  const double t = row[0];
  if (!started_) {
    // the sample period from the first two rows; comfort weighting needs at least 250 Hz
    started_ = true;
    dt_ = next_t != nullptr ? *next_t - t : 0.0;
    if (dt_ > 0.0 && dt_ <= 1.0 / kMinWeightingSampleRate_Hz) {
      for (Weighted& w : weighted_) w.filter.emplace(w.weighting, dt_);
    }
  }
  std::vector<double>& weighted = weighted_values_;  // sized once: no allocation per row
  for (std::size_t k = 0; k < weighted_.size(); ++k) {
    weighted[k] = weighted_[k].filter ? weighted_[k].filter->Step(row[weighted_[k].column]) : 0.0;
  }
  for (std::size_t w = 0; w < windows_.size(); ++w) {
    if (!InWindow(windows_[w], t, next_t == nullptr)) continue;
    Accumulators& a = acc_[w];
    ++a.n;
    for (std::size_t k = 0; k < stats_.size(); ++k) a.columns[k].Add(row[stats_[k]]);
    for (std::size_t k = 0; k < rtf_.size(); ++k) {
      if (row[rtf_[k]] >= 1.0) a.liftoff_s[k] += dt_;
    }
    if (saturated_ && row[*saturated_] != 0.0) a.saturation_s += dt_;
    for (std::size_t k = 0; k < weighted_.size(); ++k) {
      a.sum_w2[k] += weighted[k] * weighted[k];
      a.sum_w4[k] += weighted[k] * weighted[k] * weighted[k] * weighted[k];
    }
  }
}

std::vector<ModelWindowMetrics> ColumnMetrics::Finish() {
  if (has_pending_) Process(pending_, nullptr);
  has_pending_ = false;
  std::vector<ModelWindowMetrics> out;
  out.reserve(windows_.size());
  for (std::size_t w = 0; w < windows_.size(); ++w) {
    const Accumulators& a = acc_[w];
    ModelWindowMetrics m{windows_[w], a.n, {}};
    for (std::size_t k = 0; k < stats_.size(); ++k) {
      m.values.emplace_back("rms_" + columns_[stats_[k]], a.columns[k].Rms(a.n));
      m.values.emplace_back("peak_" + columns_[stats_[k]], a.columns[k].peak);
    }
    for (std::size_t k = 0; k < rtf_.size(); ++k) {
      m.values.emplace_back(fmt::format("liftoff_time{}_s", WheelSuffix(columns_[rtf_[k]])),
                            a.liftoff_s[k]);
    }
    if (saturated_) m.values.emplace_back("saturation_time_s", a.saturation_s);
    for (std::size_t k = 0; k < weighted_.size(); ++k) {
      const bool ok = weighted_[k].filter.has_value() && a.n > 0;
      m.values.emplace_back(weighted_[k].name, ok ? std::sqrt(a.sum_w2[k] / a.n) : 0.0);
      if (weighted_[k].weighting == Iso2631Weighting::kWk) {
        m.values.emplace_back("vdv_z_s_ddot_m_per_s175",
                              ok ? std::pow(a.sum_w4[k] * dt_, 0.25) : 0.0);
      }
    }
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace suspsim
