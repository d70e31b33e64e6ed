// The deployment chain's cost against the ideal run, per controller, as a table: the 15 s paper
// run ideal and deployed (1 kHz control, one period of delay, lagged and saturating actuators,
// production sensors, the Kalman estimate), timed alternately so that a machine whose speed
// drifts (a shared or throttled core) slows both alike, and the fastest of N rounds kept.
//   suspsim_chain_ratio [rounds]      (default 7)
// Goal (docs/deployment.md): deployed <= 2 x ideal.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/scenario/scenario.h"
#include "suspsim/simulation/simulator.h"

namespace {

using namespace suspsim;

/// Seconds of one whole run (the trajectory stored, as `suspsim run` does).
double TimeRun(const Plant& plant, const AnyController& controller, const Scenario& s) {
  const auto start = std::chrono::steady_clock::now();
  const SimulationResult r = Simulate(plant, controller, s.simulation, s.initial_state);
  const auto stop = std::chrono::steady_clock::now();
  if (r.trajectory.samples.empty()) std::abort();  // keeps the run, and says if it made nothing
  return std::chrono::duration<double>(stop - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  fmt::print("| controller | ideal (ms) | deployed (ms) | ratio | goal <= 2x |\n");
  fmt::print("|---|---:|---:|---:|---|\n");
  for (const ControllerKind kind : {ControllerKind::kBackstepping, ControllerKind::kBacksteppingPpf,
                                    ControllerKind::kAfppf, ControllerKind::kAfppfFtc}) {
    Scenario ideal = BuiltinScenario("paper");
    ideal.controller.kind = kind;
    const Scenario deployed = DeployedVariant(ideal);
    const AnyController ideal_controller = MakeController(ideal.controller, ideal.nominal);
    const AnyController deployed_controller = MakeController(deployed.controller, deployed.nominal);
    const Plant ideal_plant = BuildPlant(ideal);
    const Plant deployed_plant = BuildPlant(deployed);
    double best_ideal = std::numeric_limits<double>::infinity();
    double best_deployed = best_ideal;
    for (int i = 0; i < rounds; ++i) {
      best_ideal = std::min(best_ideal, TimeRun(ideal_plant, ideal_controller, ideal));
      best_deployed =
          std::min(best_deployed, TimeRun(deployed_plant, deployed_controller, deployed));
    }
    const double ratio = best_deployed / best_ideal;
    fmt::print("| {} | {:.1f} | {:.1f} | {:.3f} | {} |\n", ControllerName(kind), 1e3 * best_ideal,
               1e3 * best_deployed, ratio, ratio <= 2.0 ? "met" : "not met");
    std::fflush(stdout);
  }
  return 0;
}
