#pragma once
/// @file controller.h
/// What the half car's controllers see and command. A controller (the Controller concept of
/// blocks.h) is const and pure: it maps (time, measured state, its own internal state) to the
/// commanded virtual forces F_v*, F_psi* and to the time derivative of its internal state,
/// which the loop integrates with the plant. Controllers are built from NOMINAL parameters only.

#include <array>
#include <span>
#include <string_view>

#include "suspsim/base/blocks.h"
#include "suspsim/vehicle/half_car.h"

namespace suspsim {

/// What a controller sees: time, the measured (or estimated) plant state and the road under
/// the wheels (only the linear-quadratic law reads it, for the tire deflections).
using Measurement = StateMeasurement<HalfCarState, RoadInput>;

/// Internal signals a controller exposes for logging (z1, z2, h1, ...); names via SignalNames().
inline constexpr int kMaxControllerSignals = 10;
using ControllerSignals = std::array<double, kMaxControllerSignals>;

struct ControlOutput {
  VirtualForces command;        ///< F_v*, F_psi*
  ControllerSignals signals{};  ///< first SignalNames().size() entries are meaningful
  bool clamped_heave{false};    ///< the PPF transform clamped eta on the heave channel
  bool clamped_pitch{false};
};

}  // namespace suspsim
