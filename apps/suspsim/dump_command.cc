#include <exception>

#include <fmt/format.h>

#include "commands.h"
#include "suspsim/io/scenario_io.h"

namespace suspsim::cli {

int Dump(const std::string& name_or_file) {
  std::string toml;
  try {
    toml = SaveScenarioToString(ResolveScenario(name_or_file));
  } catch (const std::exception& e) {
    fmt::print(stderr, "suspsim dump: {}\n", e.what());
    return kExitBadInput;
  }
  fmt::print("{}", toml);
  return kExitOk;
}

}  // namespace suspsim::cli
