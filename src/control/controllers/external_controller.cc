#include "suspsim/control/controllers/external_controller.h"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace suspsim {
namespace {

constexpr std::array<std::string_view, 2> kSignalNames{"force_front_N", "force_rear_N"};

}  // namespace

ExternalController::ExternalController(std::shared_ptr<ExternalLaw> law,
                                       const HalfCarParams& nominal)
    : law_(std::move(law)),
      nominal_(nominal),
      failure_(std::make_shared<std::optional<ControllerFailure>>()) {
  if (!law_) throw std::invalid_argument("external controller: no law");
  Validate(nominal_);
}

ControlOutput ExternalController::Compute(const Measurement& y, const State&,
                                          State&) const noexcept {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  ControlOutput out;
  if (failure_->has_value()) {
    out.command = {kNaN, kNaN};
    return out;
  }
  WheelForces u;
  std::string error;
  bool ok = law_->Step(y.t_s, y.x, y.road, u, error);
  if (ok && !(std::isfinite(u.front_N) && std::isfinite(u.rear_N))) {
    ok = false;
    error = fmt::format("returned a non-finite force (front {} N, rear {} N)", u.front_N, u.rear_N);
  }
  if (!ok) {
    try {
      failure_->emplace(
          ControllerFailure{y.t_s, fmt::format("{} failed at t = {:.9g} s: {}", law_->Name(), y.t_s,
                                               error.empty() ? std::string("no message") : error)});
    } catch (...) {  // out of memory: the NaN command below still stops the run
    }
    out.command = {kNaN, kNaN};
    return out;
  }
  out.command = CombineForces(u, nominal_.cg_to_front_axle_m, nominal_.cg_to_rear_axle_m);
  out.signals[0] = u.front_N;
  out.signals[1] = u.rear_N;
  return out;
}

std::span<const std::string_view> ExternalController::SignalNames() const noexcept {
  return kSignalNames;
}

void ExternalController::Reset() {
  law_->Reset();
  failure_->reset();
}

}  // namespace suspsim
