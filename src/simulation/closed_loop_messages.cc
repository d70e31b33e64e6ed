// The texts of the loop's failure statuses (closed_loop.h): times with 9 significant digits, so
// that a collapse at 1.3e-9 s does not read "t = 0.000000 s".
#include <string>

#include <fmt/format.h>

#include "suspsim/simulation/closed_loop.h"

namespace suspsim::detail {

std::string NonFiniteSampleMessage(double t_s) {
  return fmt::format("non-finite state or force at t = {:.9g} s", t_s);
}

std::string NonFiniteStateMessage(double t_s) {
  return fmt::format("non-finite state at t = {:.9g} s", t_s);
}

std::string StepSizeCollapseMessage(double dt_s, double min_step_s, double t_s) {
  return fmt::format("step size {:.3e} s below min_step_s = {:.3e} s at t = {:.9g} s", dt_s,
                     min_step_s, t_s);
}

std::string WallTimeBudgetMessage(double budget_s, double t_s) {
  return fmt::format("wall-clock budget of {} s exhausted at t = {:.9g} s", budget_s, t_s);
}

std::string IntegratorErrorMessage(double t_s, const char* what) {
  return fmt::format("integrator could not adjust the step at t = {:.9g} s: {}", t_s, what);
}

std::string PhysicallyInvalidMessage(const std::string& what, double t_s) {
  return fmt::format("physically invalid at t = {:.9g} s: {}", t_s, what);
}

}  // namespace suspsim::detail

namespace suspsim {

std::string_view TerminationName(Termination t) noexcept {
  switch (t) {
    case Termination::kReachedEnd: return "reached_end";
    case Termination::kNonFinite: return "non_finite";
    case Termination::kStepSizeCollapse: return "step_size_collapse";
    case Termination::kWallTimeBudget: return "wall_time_budget";
    case Termination::kPhysicallyInvalid: return "physically_invalid";
    case Termination::kControllerError: return "controller_error";
  }
  return "unknown";
}

}  // namespace suspsim
