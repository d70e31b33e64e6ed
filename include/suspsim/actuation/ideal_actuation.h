#pragma once
/// @file ideal_actuation.h
/// The simplest actuation and allocation blocks (blocks.h) for any vehicle model: actuators
/// that deliver exactly what they are asked, and an allocation that passes the controller's
/// output on as the command (a law that already computes one force per actuator).

#include <array>
#include <vector>

namespace suspsim {

/// Ideal actuators: no state, no fault, no limit; they deliver their command.
template <class Forces>
struct IdealActuation {
  using Command = Forces;
  using State = std::array<double, 0>;
  struct Regime {};
  struct Delivered {
    Forces forces;
  };
  State InitialState() const noexcept { return {}; }
  Regime RegimeAt(double) const noexcept { return {}; }
  Delivered Deliver(const Forces& u, const Regime&, const State&, State&) const noexcept {
    return {u};
  }
  std::vector<double> Breakpoints(double) const { return {}; }
};

/// The controller's output is the actuators' command.
template <class Forces>
struct IdentityAllocation {
  Forces Allocate(const Forces& u) const noexcept { return u; }
};

}  // namespace suspsim
