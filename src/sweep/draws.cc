/// @file sweep/draws.cc
/// Counter-based random values (splitmix64 streams keyed by seed, draw and key) and the
/// scenario of one run.

#include "suspsim/sweep/draws.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "suspsim/base/validation_error.h"
#include "suspsim/io/scenario_io.h"

namespace suspsim::sweep {
namespace {

constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;
/// A truncated normal keeps at least 1e-3 of the mass (checked on loading): 1e7 tries fail
/// with probability below 1e-4000.
constexpr long kMaxRejections = 10'000'000;

}  // namespace

std::uint64_t Mix64(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t HashText(std::string_view text) noexcept {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char ch : text) {
    h ^= static_cast<unsigned char>(ch);
    h *= 0x100000001b3ULL;
  }
  return h;
}

CounterStream::CounterStream(std::uint64_t seed, long draw, std::string_view key) noexcept
    : key_(Mix64(Mix64(Mix64(seed + kGolden) ^ static_cast<std::uint64_t>(draw)) ^ HashText(key))) {
}

std::uint64_t CounterStream::Next() noexcept {
  ++counter_;
  return Mix64(key_ + counter_ * kGolden);
}

double CounterStream::Uniform01() noexcept { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

double CounterStream::StandardNormal() noexcept {
  const double u1 = 1.0 - Uniform01();  // (0, 1]: the logarithm is finite
  const double u2 = Uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

long long CounterStream::UniformInteger(long long lo, long long hi) noexcept {
  const std::uint64_t range =
      static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo) + 1ULL;
  if (range == 0) return static_cast<long long>(Next());  // the whole 64-bit range
  // Reject the lowest (2^64 mod range) values, then the modulo is unbiased.
  const std::uint64_t threshold = (0ULL - range) % range;
  std::uint64_t x = Next();
  while (x < threshold) x = Next();
  // Wrap-around unsigned sum, then back to signed: lo + (x mod range) without signed overflow.
  return static_cast<long long>(  // NOLINT(bugprone-misplaced-widening-cast): modular on purpose
      static_cast<std::uint64_t>(lo) + x % range);
}

ScenarioValue DrawValue(const Variable& v, std::uint64_t seed, long draw, long grid_index) {
  if (v.distribution == Distribution::kGrid)
    return v.values.at(static_cast<std::size_t>(grid_index));
  CounterStream stream(seed, draw, v.keys.front());
  switch (v.distribution) {
    case Distribution::kUniform: return v.min + (v.max - v.min) * stream.Uniform01();
    case Distribution::kNormal: return v.mean + v.std_dev * stream.StandardNormal();
    case Distribution::kTruncatedNormal:
      for (long k = 0; k < kMaxRejections; ++k) {
        const double x = v.mean + v.std_dev * stream.StandardNormal();
        if (x >= v.min && x <= v.max) return x;
      }
      throw std::runtime_error(
          fmt::format("{}: truncated normal: no value in [{}, {}] after {} draws", v.keys.front(),
                      v.min, v.max, kMaxRejections));
    case Distribution::kUniformInteger:
      return static_cast<double>(stream.UniformInteger(std::llround(v.min), std::llround(v.max)));
    case Distribution::kChoice: {
      const auto n = static_cast<long long>(v.values.size());
      return v.values[static_cast<std::size_t>(stream.UniformInteger(0, n - 1))];
    }
    case Distribution::kGrid: break;
  }
  throw std::logic_error("DrawValue: unknown distribution");
}

RunPoint DrawRun(const Study& study, long run) {
  if (run < 0 || run >= study.NumRuns()) {
    throw std::out_of_range(fmt::format("run {} of study \"{}\": allowed: 0 to {}", run, study.name,
                                        study.NumRuns() - 1));
  }
  RunPoint point;
  point.run = run;
  const long grid = study.GridSize();
  point.draw = run / grid;
  point.grid_point = run % grid;
  long rest = point.grid_point;  // mixed radix, the first grid variable fastest
  for (const Variable& v : study.variables) {
    long index = 0;
    if (!v.random()) {
      const auto n = static_cast<long>(v.values.size());
      index = rest % n;
      rest /= n;
    }
    const ScenarioValue value = DrawValue(v, study.seed, point.draw, index);
    for (const std::string& key : v.keys) {
      if (v.apply == Apply::kSet) {
        point.values.emplace_back(key, value);
        continue;
      }
      const double base = std::get<double>(GetScenarioValue(study.base, key));
      const double x = std::get<double>(value);
      point.values.emplace_back(key, v.apply == Apply::kAdd ? base + x : base * x);
    }
  }
  return point;
}

Scenario BuildRunScenario(const Study& study, const RunPoint& point) {
  Scenario s = study.base;
  const std::string source = fmt::format("run {}", point.run);
  for (const auto& [key, value] : point.values) SetScenarioValue(s, key, value, source);
  try {
    Validate(s);
  } catch (const ValidationError& e) {
    // the scenario key at fault, as a scenario file's error names it
    throw std::invalid_argument(fmt::format("{}: {}: {}", source, e.key(), e.Detail()));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{}: values rejected: {}", source, e.what()));
  }
  return s;
}

Scenario CaseScenario(const Scenario& scenario, const StudyCase& c) {
  Scenario s = scenario;
  s.controller.kind = c.controller;
  if (!c.fault) RemoveFaults(s);  // the schedule and the full car's corner faults
  return s;
}

}  // namespace suspsim::sweep
