/// @file sweep/statistics.cc

#include "suspsim/sweep/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace suspsim::sweep {

double Percentile(std::span<const double> sorted, double p) {
  if (sorted.empty()) throw std::invalid_argument("Percentile: no values");
  const double position =
      static_cast<double>(sorted.size() - 1) * std::clamp(p, 0.0, 100.0) / 100.0;
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

Statistics Summarize(std::span<const double> values, std::span<const long> runs) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  Statistics s;
  std::vector<double> finite;
  finite.reserve(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double x = values[i];
    if (!std::isfinite(x)) continue;
    finite.push_back(x);
    if (s.worst_run < 0 || x > s.worst) {
      s.worst = x;
      s.worst_run = i < runs.size() ? runs[i] : static_cast<long>(i);
    }
  }
  s.count = static_cast<long>(finite.size());
  if (finite.empty()) {
    s.mean = s.std_dev = s.p5 = s.p50 = s.p95 = s.worst = kNaN;
    return s;
  }
  // Two passes (the mean first): no cancellation for values far from zero.
  double sum = 0.0;
  for (double x : finite) sum += x;
  s.mean = sum / static_cast<double>(finite.size());
  double squares = 0.0;
  for (double x : finite) squares += (x - s.mean) * (x - s.mean);
  s.std_dev = finite.size() > 1 ? std::sqrt(squares / static_cast<double>(finite.size() - 1)) : 0.0;
  std::sort(finite.begin(), finite.end());
  s.p5 = Percentile(finite, 5.0);
  s.p50 = Percentile(finite, 50.0);
  s.p95 = Percentile(finite, 95.0);
  return s;
}

}  // namespace suspsim::sweep
