#pragma once
/// @file trajectory.h
/// The sampled closed-loop trajectory.

#include <string>
#include <string_view>
#include <vector>

#include "suspsim/controller.h"
#include "suspsim/half_car.h"

namespace suspsim {

/// One output sample: everything the CSV and the metrics need.
struct Sample {
  double t_s{};
  HalfCarState x{};
  double zs_ddot_m_per_s2{};       ///< sprung-mass heave acceleration
  double pitch_ddot_rad_per_s2{};  ///< sprung-mass pitch acceleration
  RoadInput road;
  VirtualForces commanded;  ///< F_v*, F_psi*
  VirtualForces applied;    ///< F_v, F_psi after faults (eq. 4), as applied to the body
  WheelForces wheels;       ///< F_uf, F_ur as applied (after eq. 42 and physical faults)
  WheelForces
      wheel_commands;  ///< F_uf, F_ur asked of the actuators (after eq. 42, before saturation)
  HalfCarOutputs out;  ///< deflections, RSD, tire forces, RTF with TRUE parameters
  ControllerSignals signals{};
  bool clamped_heave{false};
  bool clamped_pitch{false};
  bool saturated_front{false};  ///< the front command exceeded the actuator's force limit
  bool saturated_rear{false};
};

struct Trajectory {
  std::vector<Sample> samples;
  std::vector<std::string> signal_names;  ///< names of the meaningful Sample::signals entries
};

}  // namespace suspsim
