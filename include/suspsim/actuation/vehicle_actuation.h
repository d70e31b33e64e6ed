#pragma once
/// @file vehicle_actuation.h
/// The actuation block (blocks.h) of the quarter and the full car, in the order of the half
/// car's (half_car_blocks.h): the faults of eq. (4) on the virtual channels act on what the
/// actuators realise on the true body (the corners' forces taken to heave, pitch, roll and warp
/// with the true geometry, channel_allocation.h, faulted, and taken back), then each actuator's
/// force limit and first-order lag (actuation.h), then the faults of the physical actuators:
/// `faults.front` on both front corners, `faults.rear` on both rear ones (mu F_i + phi/2: the
/// axle's bias shared by its corners, so that the axle's force is the half car's mu F + phi). A
/// passive suspension has no actuator: nothing is delivered and no fault acts.

#include <array>
#include <cmath>
#include <vector>

#include "suspsim/actuation/actuation.h"
#include "suspsim/actuation/actuator_fault.h"
#include "suspsim/actuation/channel_allocation.h"

namespace suspsim {

template <class Model>
class VehicleActuation {
 public:
  using Forces = typename Model::Forces;
  static constexpr int kActuators = detail::kNumActuators<Forces>;
  using Command = Forces;
  using State = std::array<double, kActuators>;  ///< the lagged forces (N), with a lag
  /// The faults in effect: the schedule's, and each corner's (the full car's).
  struct Regime {
    FaultRegime schedule;
    std::array<ChannelFault, 4> corners{};
  };
  struct Delivered {
    Forces forces{};        ///< on the plant
    Forces commanded{};     ///< what the actuators were asked for, after the virtual faults
    bool saturated{false};  ///< a command beyond the force limit
  };

  /// `faults` and `corners` must outlive the block. `actuated` false: the passive suspension.
  VehicleActuation(const ActuatorConfig& actuators, const FaultSchedule& faults,
                   const CornerFaults& corners, const typename Model::Params& truth, bool actuated)
      : actuators_(actuators),
        faults_(faults),
        corners_(corners),
        allocation_(truth),
        actuated_(actuated) {}

  State InitialState() const noexcept { return {}; }
  Regime RegimeAt(double t_s) const noexcept {
    return {FaultRegimeAt(faults_, t_s), CornerFaultsAt(corners_, t_s)};
  }
  std::vector<double> Breakpoints(double t_end_s) const {
    return actuated_ ? FaultBreakpoints(faults_, corners_, t_end_s) : std::vector<double>{};
  }

  Delivered Deliver(const Forces& command, const Regime& faults, const State& lag,
                    State& lag_dot) const noexcept {
    const FaultRegime& regime = faults.schedule;
    lag_dot = {};
    Delivered out;
    if (!actuated_) return out;
    out.commanded = command;
    if (regime.heave.active || regime.pitch.active) {
      typename ChannelAllocation<Model>::Modes modes = allocation_.ToModes(command);
      modes[0] = regime.heave.Apply(modes[0]);
      if constexpr (ChannelAllocation<Model>::kChannels > 1) {
        modes[1] = regime.pitch.Apply(modes[1]);
      }
      out.commanded = allocation_.FromModes(modes);
    }
    for (int i = 0; i < kActuators; ++i) {
      const double asked = detail::ForceOf(out.commanded, i);
      const double limit = actuators_.max_force_N;
      if (limit > 0.0 && std::abs(asked) > limit) out.saturated = true;
      double force = SaturateForce(actuators_, asked);
      if (actuators_.has_lag()) {
        lag_dot[static_cast<std::size_t>(i)] =
            ActuatorForceRate(actuators_, force, lag[static_cast<std::size_t>(i)]);
        force = lag[static_cast<std::size_t>(i)];
      }
      // the quarter car's one actuator has no physical fault of its own (faults.heave is it);
      // an axle's fault acts on both its corners, its bias shared equally between them
      if constexpr (kActuators == 4) {
        const ChannelFault& fault = i < 2 ? regime.front : regime.rear;
        if (fault.active) force = fault.effectiveness * force + 0.5 * fault.bias;
        force = faults.corners[static_cast<std::size_t>(i)].Apply(force);
      }
      detail::ForceOf(out.forces, i) = force;
    }
    return out;
  }

 private:
  ActuatorConfig actuators_;
  const FaultSchedule& faults_;
  const CornerFaults& corners_;
  ChannelAllocation<Model> allocation_;
  bool actuated_;
};

}  // namespace suspsim
