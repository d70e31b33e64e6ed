/// @file fuzz_study.cc
/// libFuzzer driver for the study loader: any bytes given to LoadStudyString either load or
/// throw ScenarioError. A study that loads has at least one run, and its first and last runs
/// draw their values and build their scenarios, which may reject a combination of values (a
/// ScenarioError or std::invalid_argument naming the key: the sweep reports such a run as
/// invalid) but must not fail otherwise. Anything else (another exception, a sanitizer report, a
/// crash, a hang) is a bug; the input goes to tests/fuzz_regressions/study/ (with a replay in
/// tests/unit/fuzz_regression_test.cc, as for the other two targets).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <string_view>

#include "suspsim/io/scenario_io.h"
#include "suspsim/sweep/draws.h"
#include "suspsim/sweep/study.h"

namespace {

// Named inside studies/, so that the seeds' relative base scenarios resolve as shipped.
constexpr const char* kSourceName = SUSPSIM_SOURCE_DIR "/studies/fuzz-input.toml";

[[noreturn]] void Die(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_study: %s: %s\n", what, detail.c_str());
  std::abort();
}

void BuildRun(const suspsim::sweep::Study& study, long run) {
  const suspsim::sweep::RunPoint point = suspsim::sweep::DrawRun(study, run);
  try {
    (void)suspsim::sweep::BuildRunScenario(study, point);
  } catch (const suspsim::ScenarioError&) {
    // this run's values rejected by the scenario: an invalid run, reported as such
  } catch (const std::invalid_argument&) {
    // the same, from a value's own check
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  suspsim::sweep::Study study;
  try {
    study = suspsim::sweep::LoadStudyString(text, kSourceName);
  } catch (const suspsim::ScenarioError&) {
    return 0;  // rejected with a message: the expected outcome for most inputs
  }
  try {
    const long runs = study.NumRuns();
    if (runs < 1) Die("a loaded study has no run", std::string(text));
    BuildRun(study, 0);
    BuildRun(study, runs - 1);
  } catch (const std::exception& e) {
    Die("a loaded study could not draw or build a run",
        std::string(e.what()) + "\n" + std::string(text));
  }
  return 0;
}
