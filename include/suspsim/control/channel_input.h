#pragma once
/// @file channel_input.h
/// What a law of one body channel sees at one instant: the laws that act channel by channel
/// (vehicle_laws.h) serve every vehicle model through it.

#include <cstddef>

namespace suspsim {

/// Body channel c of a vehicle model (heave, pitch, roll: the body coordinates come first in
/// every model's state, each with its rate) at one instant.
struct ChannelInput {
  std::size_t channel{};  ///< 0 heave, 1 pitch, 2 roll
  double t_s{};
  double e{};      ///< the channel's coordinate q_c (m or rad): the error to regulate to 0
  double e_dot{};  ///< its rate (m/s or rad/s)
  /// l_c = -Q_c: the force (N) or moment (N m) that cancels the nominal suspension's
  /// generalised force Q_c on the channel (the half car's SF for heave, -M_s for pitch)
  double load{};
  double inertia{};          ///< the nominal body's J_c (kg or kg m^2)
  double inverse_inertia{};  ///< 1/J_c, computed once by the law's owner
};

}  // namespace suspsim
