#pragma once
/// @file sweep/draws.h
/// The values of one run of a study. Counter-based: the random numbers of variable v in run i
/// come from a generator seeded by hash(study seed, draw index of i, first key of v), so a
/// run's values depend only on the study seed and its index, never on threads, ranks or the
/// order runs are done in; adding or removing another variable does not change them; and every
/// grid point of one draw sees the same random values (common random numbers).

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "suspsim/io/scenario_edit.h"
#include "suspsim/scenario/scenario.h"
#include "suspsim/sweep/study.h"

namespace suspsim::sweep {

/// splitmix64's finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mix.
std::uint64_t Mix64(std::uint64_t z) noexcept;

/// FNV-1a of a string, 64 bits.
std::uint64_t HashText(std::string_view text) noexcept;

/// A counter-based stream: the k-th number is Mix64(key + (k + 1) * golden ratio), the
/// splitmix64 sequence. Distributions are computed here (not with <random>'s distributions,
/// whose algorithms differ between standard libraries).
class CounterStream {
 public:
  explicit CounterStream(std::uint64_t key) noexcept : key_(key) {}
  /// The stream of (study seed, draw index, key).
  CounterStream(std::uint64_t seed, long draw, std::string_view key) noexcept;
  std::uint64_t Next() noexcept;
  /// Uniform on [0, 1) with 53 random bits.
  double Uniform01() noexcept;
  /// Standard normal (Box-Muller; the second value of a pair is not reused).
  double StandardNormal() noexcept;
  /// Uniform integer in [lo, hi] (Lemire's method with rejection, no modulo bias).
  long long UniformInteger(long long lo, long long hi) noexcept;

 private:
  std::uint64_t key_;
  std::uint64_t counter_{0};
};

/// The values of one run: its index, draw and grid point, and the value each varied key takes
/// (after `apply`), in Study::VariedKeys() order.
struct RunPoint {
  long run{0};
  long draw{0};
  long grid_point{0};
  std::vector<std::pair<std::string, ScenarioValue>> values;
};

/// The value variable `v` produces in draw `draw` at grid index `grid_index` (for a grid
/// variable, its own index), before `apply`.
ScenarioValue DrawValue(const Variable& v, std::uint64_t seed, long draw, long grid_index);

/// The values of run `run` (0 <= run < study.NumRuns()); throws std::out_of_range otherwise.
RunPoint DrawRun(const Study& study, long run);

/// The base scenario with the run's values set, validated. Throws ScenarioError or, for a value
/// the scenario rejects, std::invalid_argument "run N: KEY: value V: why" (KEY the scenario key
/// at fault, which may be another than the varied one).
Scenario BuildRunScenario(const Study& study, const RunPoint& point);

/// The scenario of one case: `scenario` with the case's controller and, for fault off, no fault.
Scenario CaseScenario(const Scenario& scenario, const StudyCase& c);

}  // namespace suspsim::sweep
