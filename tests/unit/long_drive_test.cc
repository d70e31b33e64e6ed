// Long drives: a run hands every sample to its consumers and keeps none, and a long synthesised
// road is streamed in segments, so a drive's memory does not grow with its length and its
// metrics are those of the same drive stored whole.

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <variant>
#include <vector>

#include "suspsim/analysis/metrics.h"
#include "suspsim/io/builtin_scenarios.h"
#include "suspsim/io/run_case.h"
#include "suspsim/road/road.h"
#include "suspsim/scenario/scenario.h"
#include "suspsim/simulation/simulator.h"

namespace suspsim {
namespace {

// The paper's car and Back-PPF on an ISO 8608 class C road at 72 km/h, with a window over the
// whole drive and one late in it.
Scenario IsoDrive(double duration_s) {
  Scenario s = BuiltinScenario("paper");
  s.name = "iso_c_long_drive";
  Iso8608Spec road;
  road.road_class = 'C';
  road.speed_m_per_s = 20.0;
  s.road = road;
  s.faults = FaultSchedule{};
  s.controller.kind = ControllerKind::kBacksteppingPpf;
  s.simulation.duration_s = duration_s;
  s.metric_windows = {{"whole", 0.0, duration_s}, {"late", 0.8 * duration_s, duration_s}};
  return s;
}

// The drive's profile kept whole, the way BuildRoad synthesised every ISO 8608 road before
// streaming: the true wheelbase, long enough for the run.
SampledRoad WholeRoadOf(const Scenario& s) {
  Iso8608Spec spec = std::get<Iso8608Spec>(s.road);
  spec.wheelbase_m = s.truth.cg_to_front_axle_m + s.truth.cg_to_rear_axle_m;
  spec.length_m = std::max(spec.length_m,
                           spec.speed_m_per_s * s.simulation.duration_s + spec.wheelbase_m + 1.0);
  return MakeIso8608Road(spec);
}

std::vector<double> MetricValues(WindowMetrics m) {
  std::vector<double> values;
  VisitMetricFields(m, [&](const char*, double& v) { values.push_back(v); });
  return values;
}

// 200 s is 4 km of road, 80 001 samples: streamed. The same drive the way every run was made
// before streaming (the profile synthesised whole, every sample stored, the metrics computed from
// the stored trajectory) gives the same metrics and the same envelope episodes bit for bit.
TEST(LongDriveTest, StreamedDriveEqualsTheStoredWholeRoadDrive) {
  const Scenario s = IsoDrive(200.0);
  ASSERT_TRUE(
      std::holds_alternative<StreamedRoad>(BuildRoad(s.road, s.truth, s.simulation.duration_s)));
  const CaseRun streamed = RunCase(s);
  ASSERT_EQ(streamed.status.reason, Termination::kReachedEnd);
  ASSERT_TRUE(streamed.trajectory.samples.empty());  // nothing was kept

  Plant plant = BuildPlant(s);
  plant.road = WholeRoadOf(s);
  const SimulationResult stored =
      Simulate(plant, MakeController(s.controller, s.nominal), s.simulation, s.initial_state);
  ASSERT_EQ(stored.trajectory.samples.size(), 200'001u);
  const std::vector<WindowMetrics> old_way =
      ComputeAllWindowMetrics(stored.trajectory, s.metric_windows);
  ASSERT_EQ(old_way.size(), streamed.report.windows.size());
  for (std::size_t w = 0; w < old_way.size(); ++w) {
    EXPECT_EQ(MetricValues(streamed.report.windows[w]), MetricValues(old_way[w]))
        << old_way[w].window.name;
  }
  EXPECT_GT(old_way[0].rms_zs_ddot_m_per_s2, 1e-3);  // the road does move the car (6.9e-3)
  const std::vector<EnvelopeEpisode> exits =
      FindEnvelopeExits(stored.trajectory, s.heave_envelope, s.pitch_envelope);
  ASSERT_EQ(exits.size(), streamed.report.envelope_exits.size());
  for (std::size_t i = 0; i < exits.size(); ++i) {
    EXPECT_EQ(exits[i].start_s, streamed.report.envelope_exits[i].start_s);
    EXPECT_EQ(exits[i].worst_ratio, streamed.report.envelope_exits[i].worst_ratio);
  }
}

// The peak resident memory (getrusage of a child process) of a passive car's drive without
// outputs, with the profile kept whole or as the run keeps it.
long PeakResidentKiB(double duration_s, bool whole_road) {
  const pid_t pid = fork();
  if (pid == 0) {
    Scenario s = IsoDrive(duration_s);
    s.controller.kind = ControllerKind::kPassive;
    int code = 0;
    if (whole_road) {
      Plant plant = BuildPlant(s);
      plant.road = WholeRoadOf(s);
      WindowMetricsSink metrics(s.metric_windows);
      const SimulationStatus status = Simulate(plant, MakeController(s.controller, s.nominal),
                                               s.simulation, s.initial_state, metrics);
      code = status.reason == Termination::kReachedEnd ? 0 : 1;
    } else {
      code = RunCase(s).status.reason == Termination::kReachedEnd ? 0 : 1;
    }
    _exit(code);
  }
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    ADD_FAILURE() << "the drive of " << duration_s << " s did not reach its end";
    return -1;
  }
  return usage.ru_maxrss;  // KiB on Linux
}

// From a 100 s to a 500 s drive (2 km to 10 km of road, 8 km more), the peak memory of a run
// stays within 1 MiB. The same drives with the profile kept whole grow by its 16 bytes per
// sample (heights and moments, 2.6 MB; measured: 2.8 MiB): the measurement sees a growth of that
// size.
TEST(LongDriveTest, PeakMemoryDoesNotGrowWithTheHorizon) {
  const long short_kib = PeakResidentKiB(100.0, false);
  const long long_kib = PeakResidentKiB(500.0, false);
  ASSERT_GT(short_kib, 0);
  ASSERT_GT(long_kib, 0);
  EXPECT_LT(long_kib - short_kib, 1024) << short_kib << " KiB -> " << long_kib << " KiB";
  const long whole_short_kib = PeakResidentKiB(100.0, true);
  const long whole_long_kib = PeakResidentKiB(500.0, true);
  EXPECT_GT(whole_long_kib - whole_short_kib, 2048)
      << whole_short_kib << " KiB -> " << whole_long_kib << " KiB";
}

}  // namespace
}  // namespace suspsim
