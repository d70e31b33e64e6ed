#pragma once
/// @file passive.h
/// The passive suspension: no actuator, F_v* = F_psi* = 0 (and no fault can act).

#include "suspsim/control/controller.h"

namespace suspsim {

class Passive {
 public:
  using State = std::array<double, 0>;
  using Measurement = suspsim::Measurement;
  State InitialState() const noexcept { return {}; }
  ControlOutput Compute(const Measurement&, const State&, State&) const noexcept { return {}; }
  std::span<const std::string_view> SignalNames() const noexcept { return {}; }
  std::span<const std::string_view> StateNames() const noexcept { return {}; }
};

}  // namespace suspsim
