#pragma once
/// @file actuator_fault.h
/// Actuator faults of eq. (4): inside a window [start, end) the applied force is
/// F = mu F* + phi, with effectiveness mu in [0, 1] and bias phi. Lock-in-place is mu = 0 with
/// phi the stuck value. Faults act on the virtual channels F_v, F_psi (as in the paper) and/or
/// on the physical front/rear actuators after the split of eq. (42).

#include <string_view>
#include <vector>

#include "suspsim/half_car.h"

namespace suspsim {

struct FaultWindow {
  double start_s{0.0};
  double end_s{0.0};          ///< exclusive
  double effectiveness{1.0};  ///< mu in [0, 1]
  double bias{0.0};           ///< phi: N for force channels, N m for the pitch channel
  bool operator==(const FaultWindow&) const = default;
};

/// Non-overlapping windows per channel.
struct FaultSchedule {
  std::vector<FaultWindow> heave;  ///< F_v (N)
  std::vector<FaultWindow> pitch;  ///< F_psi (N m)
  std::vector<FaultWindow> front;  ///< F_uf (N), physical front actuator
  std::vector<FaultWindow> rear;   ///< F_ur (N), physical rear actuator
  bool operator==(const FaultSchedule&) const = default;
  bool empty() const noexcept {
    return heave.empty() && pitch.empty() && front.empty() && rear.empty();
  }
};

/// Throws std::invalid_argument when a window has end <= start, a non-finite value,
/// effectiveness outside [0, 1], or overlaps another window of the same channel.
void Validate(const FaultSchedule& faults);

/// mu F + phi for the window containing t, or F when none does.
double ApplyFault(const std::vector<FaultWindow>& windows, double t_s, double commanded) noexcept;

/// Eq. (4) on both virtual channels.
VirtualForces ApplyVirtualFaults(const FaultSchedule& f, double t_s,
                                 const VirtualForces& commanded) noexcept;
/// The same on the physical actuators.
WheelForces ApplyPhysicalFaults(const FaultSchedule& f, double t_s,
                                const WheelForces& commanded) noexcept;

/// Window edges in (0, t_end), sorted and unique: the simulator steps exactly onto each.
std::vector<double> FaultBreakpoints(const FaultSchedule& f, double t_end_s);

}  // namespace suspsim
