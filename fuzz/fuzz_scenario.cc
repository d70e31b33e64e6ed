/// @file fuzz_scenario.cc
/// libFuzzer driver for the scenario loader: any bytes given to LoadScenarioString either load
/// or throw ScenarioError (std::invalid_argument for a built-in name, never here). A scenario
/// that loads must save (SaveScenarioToString) and load back to an equal scenario, the
/// round-trip promise of scenario_io.h. Anything else (another exception, a sanitizer report,
/// a crash, a hang) is a bug; the input goes to tests/fuzz_regressions/.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include "suspsim/io/scenario_io.h"

namespace {

// Named inside scenarios/, so that the seeds' relative road.csv_path finds the shipped road.
constexpr const char* kSourceName = SUSPSIM_SOURCE_DIR "/scenarios/fuzz-input.toml";

[[noreturn]] void Die(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_scenario: %s: %s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  suspsim::Scenario scenario;
  try {
    scenario = suspsim::LoadScenarioString(text, kSourceName);
  } catch (const suspsim::ScenarioError&) {
    return 0;  // rejected with a message: the expected outcome for most inputs
  }
  // A loaded scenario is valid: saving and reloading it must not throw, and must round-trip.
  std::string saved;
  try {
    saved = suspsim::SaveScenarioToString(scenario);
    const suspsim::Scenario reloaded = suspsim::LoadScenarioString(saved, kSourceName);
    if (!(reloaded == scenario)) Die("round trip changed the scenario", saved);
  } catch (const std::exception& e) {
    Die("a loaded scenario did not save and reload", std::string(e.what()) + "\n" + saved);
  }
  return 0;
}
