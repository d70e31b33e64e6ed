// suspsim_controller_create_from_scenario: the C controller from a scenario (a built-in name
// or a TOML file), in the scenario layer, so that the core's C interface links no TOML reader.

#include "c_api_error.h"
#include "controller_c_internal.h"
#include "suspsim/controller_c.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/scenario/scenario.h"

namespace {
using suspsim::c_api::Fail;
using suspsim::c_api::Guard;
}  // namespace

extern "C" {

suspsim_status suspsim_controller_create_from_scenario(const char* name_or_file,
                                                       suspsim_controller** out) {
  if (out == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "out: NULL");
  *out = nullptr;
  if (name_or_file == nullptr) return Fail(SUSPSIM_ERROR_NULL_ARGUMENT, "name_or_file: NULL");
  return Guard([&] {
    const suspsim::Scenario s = suspsim::ResolveScenario(name_or_file);
    suspsim::Validate(s);
    if (s.model != suspsim::VehicleModelKind::kHalf) {
      return Fail(SUSPSIM_ERROR_UNSUPPORTED,
                  "plant.model: the C interface serves the half car; allowed: \"half\"");
    }
    return suspsim::c_api::CreateController(s.controller, s.nominal, out);
  });
}

}  // extern "C"
