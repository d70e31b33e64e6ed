#pragma once
/// @file controller.h
/// The one small controller interface (style rule 2). A controller is const and pure: it maps
/// (time, measured state, its own internal state) to the commanded virtual forces F_v*, F_psi*
/// and to the time derivative of its internal state. The simulator integrates that internal
/// state with the plant. Controllers are built from NOMINAL parameters only.

#include <array>
#include <concepts>
#include <span>
#include <string_view>

#include "suspsim/half_car.h"

namespace suspsim {

/// What a controller sees: time and the measured plant state.
struct Measurement {
  double t_s{};
  HalfCarState x{};
};

/// Internal signals a controller exposes for logging (z1, z2, h1, ...); names via SignalNames().
inline constexpr int kMaxControllerSignals = 10;
using ControllerSignals = std::array<double, kMaxControllerSignals>;

struct ControlOutput {
  VirtualForces command;        ///< F_v*, F_psi*
  ControllerSignals signals{};  ///< first SignalNames().size() entries are meaningful
  bool clamped_heave{false};    ///< the PPF transform clamped eta on the heave channel
  bool clamped_pitch{false};
};

/// State is a std::array<double, N> (N may be 0).
// clang-format 14 would spell the noexcept requirement below "noexcept->".
// clang-format off
template <class C>
concept Controller = requires(const C& c, const Measurement& y, const typename C::State& s,
                              typename C::State& s_dot) {
  { c.InitialState() } -> std::same_as<typename C::State>;
  { c.Compute(y, s, s_dot) } noexcept -> std::same_as<ControlOutput>;
  { c.SignalNames() } -> std::same_as<std::span<const std::string_view>>;
  { c.StateNames() } -> std::same_as<std::span<const std::string_view>>;
};
// clang-format on

}  // namespace suspsim
