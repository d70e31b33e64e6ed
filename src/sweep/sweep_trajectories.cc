/// @file sweep/sweep_trajectories.cc
/// The groups of trajectories.h5, named and attributed from the run's results.

#include "suspsim/sweep/sweep_trajectories.h"

#include <cstdint>
#include <stdexcept>
#include <variant>

#include <fmt/format.h>

namespace suspsim::sweep {

std::string RunGroupName(long run) { return fmt::format("run_{:06d}", run); }

std::string CaseGroupName(const StudyCase& c) {
  return fmt::format("{}_fault-{}", CaseControllerName(c), c.fault ? "on" : "off");
}

SweepTrajectories::SweepTrajectories(const std::filesystem::path& dir, const Study& study)
    : archive_(dir / "trajectories.h5", {{"study", study.name}, {"scenario", study.base.name}}) {}

void SweepTrajectories::Append(const RunResult& result) {
  const RunPoint& point = result.point;
  Hdf5Attributes run_attributes{{"run", std::int64_t{point.run}},
                                {"draw", std::int64_t{point.draw}}};
  for (const auto& [key, value] : point.values) {
    std::visit([&, &k = key](const auto& v) { run_attributes.push_back({k, v}); }, value);
  }
  const std::string run_group = RunGroupName(point.run);
  archive_.AddGroup(run_group, run_attributes);
  for (const CaseResult& c : result.cases) {
    Hdf5Attributes attributes{{"controller", CaseControllerName(c.study_case)},
                              {"fault", std::string(c.study_case.fault ? "on" : "off")},
                              {"status", c.status},
                              {"t_end_s", c.t_end_s}};
    if (!c.cause.empty()) attributes.push_back({"cause", c.cause});
    const std::string name = run_group + "/" + CaseGroupName(c.study_case);
    if (!c.has_report) {  // invalid values: nothing was simulated
      archive_.AddGroup(name, attributes);
      continue;
    }
    if (!c.columns) {
      throw std::invalid_argument(
          fmt::format("run {} case {}: its trajectory was not kept", point.run, name));
    }
    archive_.AddTrajectory(name, attributes, c.trajectory, *c.columns);
  }
}

void SweepTrajectories::Commit() { archive_.Commit(); }

}  // namespace suspsim::sweep
