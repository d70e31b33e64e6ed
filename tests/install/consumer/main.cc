// Simulates 1 s of a scenario with the installed library and prints its status and one metric.
#include <cstdio>
#include <exception>

#include "suspsim/analysis/metrics.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/scenario/scenario.h"

int main(int argc, char** argv) {
  try {
    suspsim::Scenario s = suspsim::ResolveScenario(argc > 1 ? argv[1] : "paper");
    s.simulation.duration_s = 1.0;
    s.metric_windows = {{"all", 0.0, 1.0}};
    const suspsim::SimulationResult r = suspsim::Simulate(s);
    const suspsim::WindowMetrics m =
        suspsim::ComputeWindowMetrics(r.trajectory, s.metric_windows.front());
    std::printf("consumer: %s, %zu samples, rms_zs_m = %.6e\n",
                std::string(suspsim::TerminationName(r.status.reason)).c_str(),
                r.trajectory.samples.size(), m.rms_zs_m);
    return r.status.ok() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 2;
  }
}
