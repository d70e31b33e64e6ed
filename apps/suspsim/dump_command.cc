#include <exception>

#include <fmt/format.h>

#include "commands.h"
#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/io/scenario_overrides.h"

namespace suspsim::cli {

int Dump(const DumpOptions& o) {
  std::string toml;
  try {
    Scenario s = ResolveScenario(o.scenario);
    if (o.chain == "deployed") s = DeployedVariant(std::move(s));
    for (const std::string& a : o.sets) ApplySetOverride(s, a);
    Validate(s);
    toml = SaveScenarioToString(s);
  } catch (const std::exception& e) {
    fmt::print(stderr, "suspsim dump: {}\n", e.what());
    return kExitBadInput;
  }
  fmt::print("{}", toml);
  return kExitOk;
}

}  // namespace suspsim::cli
