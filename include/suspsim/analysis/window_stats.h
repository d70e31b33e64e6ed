#pragma once
/// @file window_stats.h
/// Metrics over named time windows, computed as the samples stream by (a SampleConsumer of
/// blocks.h), for any sample type: which samples fall in which window, and the RMS and peak of
/// named fields over each. Memory does not grow with the horizon.
///
/// A window is half-open, start <= t < end, like the fault windows, so that "5-10 s" is exactly
/// a fault window and leaves out the force step at its end; a window that ends at the last
/// sample of the run includes it (so "0-15s" covers all 15001 samples of a 15 s run). A sample
/// is therefore judged once the next one has arrived, or the stream has ended.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "suspsim/base/blocks.h"

namespace suspsim {

/// A time window [start, end) over which metrics are taken; the last sample of a run is
/// included when the window ends there.
struct TimeWindow {
  std::string name;  ///< e.g. "0-15s"
  double start_s{0.0};
  double end_s{0.0};
  bool operator==(const TimeWindow&) const = default;
};

/// Whether a sample at t_s belongs to `window` (with a nanosecond-scale tolerance on both
/// edges); `is_last`: it is the last sample of the run.
bool InWindow(const TimeWindow& window, double t_s, bool is_last) noexcept;

/// Holds the latest sample of a stream until the next arrives, so that each is processed
/// knowing whether it is the last and what the sample period is.
template <class Sample>
class OneSampleLookahead {
 public:
  /// Calls process(previous, &s) for the sample before s, if any, and keeps s.
  template <class Process>
  void Push(const Sample& s, Process&& process) {
    if (has_pending_) process(pending_, &s);
    pending_ = s;
    has_pending_ = true;
  }
  /// Calls process(last, nullptr) for the sample kept, if any.
  template <class Process>
  void Flush(Process&& process) {
    if (has_pending_) process(pending_, static_cast<const Sample*>(nullptr));
    has_pending_ = false;
  }

 private:
  Sample pending_{};
  bool has_pending_{false};
};

/// Running sum of squares and peak of |v|.
struct RmsPeak {
  double sum_sq{0.0};
  double peak{0.0};
  void Add(double v) noexcept {
    sum_sq += v * v;
    peak = std::max(peak, std::abs(v));
  }
  double Rms(int n) const noexcept { return n > 0 ? std::sqrt(sum_sq / n) : 0.0; }
};

/// RMS and peak of |field| for every window and every named field of a sample type.
template <class Sample>
class WindowStats {
 public:
  using Getter = double (*)(const Sample&);
  struct Field {
    std::string name;
    Getter get;
  };
  struct Result {
    int num_samples{0};
    double rms{0.0};
    double peak{0.0};
  };

  WindowStats(std::vector<TimeWindow> windows, std::vector<Field> fields)
      : windows_(std::move(windows)),
        fields_(std::move(fields)),
        acc_(windows_.size() * fields_.size()),
        counts_(windows_.size(), 0) {}

  void Begin(const StreamInfo&) {}
  void Consume(const Sample& s) {
    lookahead_.Push(s, [this](const Sample& x, const Sample* next) { Add(x, next == nullptr); });
  }
  /// Takes in the last sample; call once, after the run.
  void Finish() {
    lookahead_.Flush([this](const Sample& x, const Sample* next) { Add(x, next == nullptr); });
  }

  const std::vector<TimeWindow>& windows() const noexcept { return windows_; }
  const std::vector<Field>& fields() const noexcept { return fields_; }
  Result Of(std::size_t window, std::size_t field) const noexcept {
    const RmsPeak& a = acc_[window * fields_.size() + field];
    return {counts_[window], a.Rms(counts_[window]), a.peak};
  }

 private:
  void Add(const Sample& s, bool is_last) {
    for (std::size_t w = 0; w < windows_.size(); ++w) {
      if (!InWindow(windows_[w], s.t_s, is_last)) continue;
      ++counts_[w];
      for (std::size_t f = 0; f < fields_.size(); ++f) {
        acc_[w * fields_.size() + f].Add(fields_[f].get(s));
      }
    }
  }

  std::vector<TimeWindow> windows_;
  std::vector<Field> fields_;
  std::vector<RmsPeak> acc_;  // window-major
  std::vector<int> counts_;
  OneSampleLookahead<Sample> lookahead_;
};

}  // namespace suspsim
