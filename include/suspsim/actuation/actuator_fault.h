#pragma once
/// @file actuator_fault.h
/// Actuator faults of eq. (4): inside a window [start, end) the applied force is
/// F = mu F* + phi, with effectiveness mu in [0, 1] and bias phi. Lock-in-place is mu = 0 with
/// phi the stuck value. Faults act on the virtual channels F_v, F_psi (as in the paper) and/or
/// on the physical front/rear actuators after the split of eq. (42).

#include <algorithm>
#include <array>
#include <string_view>
#include <vector>

#include "suspsim/vehicle/half_car.h"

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

/// The fault of one channel at one instant: `active` when a window contains it.
struct ChannelFault {
  bool active{false};
  double effectiveness{1.0};
  double bias{0.0};
  /// mu F + phi when active, else F: exactly ApplyFault at that instant.
  double Apply(double commanded) const noexcept {
    return active ? effectiveness * commanded + bias : commanded;
  }
};

/// Every channel's fault at one instant. The simulator freezes the regime per step segment
/// (no window edge lies inside one), so it looks the windows up once per segment, not at
/// every stage.
struct FaultRegime {
  ChannelFault heave;
  ChannelFault pitch;
  ChannelFault front;
  ChannelFault rear;
};
FaultRegime FaultRegimeAt(const FaultSchedule& f, double t_s) noexcept;

/// ApplyVirtualFaults / ApplyPhysicalFaults at the regime's instant.
inline VirtualForces ApplyVirtualFaults(const FaultRegime& r,
                                        const VirtualForces& commanded) noexcept {
  return {.heave_N = r.heave.Apply(commanded.heave_N),
          .pitch_Nm = r.pitch.Apply(commanded.pitch_Nm)};
}
inline WheelForces ApplyPhysicalFaults(const FaultRegime& r,
                                       const WheelForces& commanded) noexcept {
  return {.front_N = r.front.Apply(commanded.front_N), .rear_N = r.rear.Apply(commanded.rear_N)};
}

/// Window edges in (0, t_end), sorted and unique: the simulator steps exactly onto each.
std::vector<double> FaultBreakpoints(const FaultSchedule& f, double t_end_s);

/// Faults of the single actuators of a car with one at each corner (the full car's
/// faults.front_left, ..., in its corner order), after the schedule's channel and axle faults.
struct CornerFaults {
  std::array<std::vector<FaultWindow>, 4> corners;
  bool operator==(const CornerFaults&) const = default;
  bool empty() const noexcept {
    return std::all_of(corners.begin(), corners.end(), [](const auto& c) { return c.empty(); });
  }
};
/// Throws ValidationError as Validate(FaultSchedule) does, the channel of corner i named
/// names[i].
void Validate(const CornerFaults& faults, const std::array<std::string_view, 4>& names);
/// Each corner's fault at one instant.
std::array<ChannelFault, 4> CornerFaultsAt(const CornerFaults& f, double t_s) noexcept;
/// FaultBreakpoints of the schedule and the corners together.
std::vector<double> FaultBreakpoints(const FaultSchedule& f, const CornerFaults& corners,
                                     double t_end_s);

}  // namespace suspsim
