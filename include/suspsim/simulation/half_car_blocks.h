#pragma once
/// @file half_car_blocks.h
/// The half car's blocks for the loop of closed_loop.h: the plant on its road, the actuators
/// with their faults, the front/rear split of the controllers' virtual forces, and the
/// sensors of sampled-data control. simulator.h composes them for the built-in controllers;
/// a law of one's own composes them the same way.

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "suspsim/actuation/actuation.h"
#include "suspsim/actuation/actuator_fault.h"
#include "suspsim/base/blocks.h"
#include "suspsim/control/controller.h"
#include "suspsim/estimation/kalman_filter.h"
#include "suspsim/road/road.h"
#include "suspsim/sensing/vehicle_sensors.h"
#include "suspsim/simulation/delay_line.h"
#include "suspsim/simulation/trajectory.h"
#include "suspsim/vehicle/detail/half_car_inline.h"
#include "suspsim/vehicle/half_car.h"
#include "suspsim/vehicle/plant_physics.h"

namespace suspsim {

/// What the half car's actuators deliver, and what a sample logs of it.
struct HalfCarDelivered {
  WheelForces forces;           ///< F_uf, F_ur on body and wheels, after every fault
  VirtualForces applied;        ///< the same as F_v, F_psi with the true axle distances (eq. 2)
  WheelForces wheel_commands;   ///< asked of the actuators (after the virtual-channel faults)
  bool saturated_front{false};  ///< the front command exceeded the force limit
  bool saturated_rear{false};
};

/// The true half car (eqs. 1-3 with errata E1/E2) on its road, with the physics of a real car
/// if asked for (plant_physics.h: unilateral tires, end stops, the validity limits). Keeps a
/// reference to the road profile: the profile must outlive the block.
class HalfCarPlant {
 public:
  using State = HalfCarState;
  using Road = RoadInput;
  using Forces = WheelForces;
  using Sample = suspsim::Sample;

  HalfCarPlant(const HalfCarParams& truth, MomentArms arms, const RoadProfile& road,
               const PlantPhysics& physics = {})
      : truth_(truth),
        arms_(arms),
        road_(road),
        road_eval_(road),
        physics_(physics),
        static_load_(StaticWheelLoads(truth)),
        physical_(physics.changes_dynamics()) {}

  const HalfCarParams& truth() const noexcept { return truth_; }
  const PlantPhysics& physics() const noexcept { return physics_; }

  RoadInput RoadAt(double t_s) const noexcept { return road_eval_.Evaluate(t_s); }
  [[gnu::always_inline]] inline HalfCarState Derivatives(const HalfCarState& x,
                                                         const RoadInput& road,
                                                         const WheelForces& u) const noexcept {
    if (physical_) {
      return detail::PhysicalDerivativesOf(truth_, physics_, static_load_, arms_, x, road, u);
    }
    return detail::DerivativesOf(truth_, arms_, x, road, u);
  }
  std::vector<double> Breakpoints(double t_end_s) const { return RoadBreakpoints(road_, t_end_s); }

  /// The logged sample: the plant's outputs with the TRUE parameters (the tire forces the road
  /// takes, the stop forces), the controller's command and signals, and what the actuators
  /// delivered.
  template <class Parts>
  Sample MakeSample(const Parts& p) const noexcept {
    Sample s;
    s.t_s = p.t_s;
    s.x = p.x;
    s.zs_ddot_m_per_s2 = p.x_dot[kZsDot];
    s.pitch_ddot_rad_per_s2 = p.x_dot[kPitchDot];
    s.road = p.road;
    s.commanded = p.control.command;
    s.applied = p.delivered.applied;
    s.wheels = p.delivered.forces;
    s.wheel_commands = p.delivered.wheel_commands;
    s.out = CalcOutputs(truth_, s.x, p.road);
    s.signals = p.control.signals;
    s.clamped_heave = p.control.clamped_heave;
    s.clamped_pitch = p.control.clamped_pitch;
    s.saturated_front = p.delivered.saturated_front;
    s.saturated_rear = p.delivered.saturated_rear;
    if (physical_) AddPhysics(s);
    return s;
  }

  /// Why the sample is beyond what the model means (empty when it is not): a deflection beyond
  /// validity_deflection_factor z_M without end stops, or an actuator force beyond
  /// validity_force_N.
  std::string PhysicalViolation(const Sample& s) const;

 private:
  void AddPhysics(Sample& s) const noexcept {
    const detail::PhysicalForces f =
        detail::PhysicalForcesOf(truth_, physics_, static_load_, s.x, s.out.suspension, s.road);
    s.stop_front_N = f.stop_front_N;
    s.stop_rear_N = f.stop_rear_N;
    s.airborne_front = f.tire.front_N >= static_load_.front_N;
    s.airborne_rear = f.tire.rear_N >= static_load_.rear_N;
    s.out.tire_front_N = f.tire.front_N;
    s.out.tire_rear_N = f.tire.rear_N;
    const double total_weight_N = static_load_.front_N + static_load_.rear_N;
    s.out.rtf_sum = (f.tire.front_N + f.tire.rear_N) / total_weight_N;
    s.out.rtf_front = f.tire.front_N / static_load_.front_N;
    s.out.rtf_rear = f.tire.rear_N / static_load_.rear_N;
  }

  HalfCarParams truth_;
  MomentArms arms_;
  const RoadProfile& road_;
  PreparedRoad road_eval_;
  PlantPhysics physics_;
  WheelForces static_load_;
  bool physical_;
};

/// Eq. (42) with the axle distances the controller knows (nominal): the front/rear split of the
/// commanded heave force and pitch moment.
struct NominalSplit {
  double cg_to_front_axle_m{};
  double cg_to_rear_axle_m{};
  WheelForces Allocate(const ControlOutput& output) const noexcept {
    return SplitForces(output.command, cg_to_front_axle_m, cg_to_rear_axle_m);
  }
};

/// The allocation of a controller that drives no actuator (the passive suspension).
struct NoAllocation {
  WheelForces Allocate(const ControlOutput&) const noexcept { return {}; }
};

/// The front and rear actuators of the true car: the virtual-channel faults of eq. (4) on what
/// they realise on the true body, then saturation, the first-order lag or the second-order
/// servo with its rate limit, and the faults of the physical actuators.
class HalfCarActuation {
 public:
  using Command = WheelForces;
  /// F_uf, F_ur (N) of the lag or servo, then the servo's dF_uf/dt, dF_ur/dt (N/s); zero and
  /// unused without them.
  using State = std::array<double, 4>;
  using Regime = FaultRegime;
  using Delivered = HalfCarDelivered;

  HalfCarActuation(const ActuatorConfig& actuators, const FaultSchedule& faults,
                   const HalfCarParams& truth) noexcept
      : actuators_(actuators),
        faults_(faults),
        c_m_(truth.cg_to_front_axle_m),
        d_m_(truth.cg_to_rear_axle_m) {}

  State InitialState() const noexcept { return {}; }
  FaultRegime RegimeAt(double t_s) const noexcept { return FaultRegimeAt(faults_, t_s); }
  std::vector<double> Breakpoints(double t_end_s) const {
    return FaultBreakpoints(faults_, t_end_s);
  }

  /// The faults of eq. (4) act on what the actuators realise on the true body,
  /// F = mu F_realised + phi, and are split back in the true geometry; then saturation, the lag
  /// and the physical faults. What reaches the body is recombined by eq. (2) with the true
  /// distances (the plant's own right-hand side does the same).
  [[gnu::always_inline]] inline HalfCarDelivered Deliver(const WheelForces& command,
                                                         const FaultRegime& regime,
                                                         const State& lag,
                                                         State& lag_dot) const noexcept {
    const WheelForces wheel_commands = FaultyCommands(command, regime);
    WheelForces delivered = Saturated(wheel_commands);
    lag_dot = {};
    if (actuators_.has_lag()) {
      lag_dot[0] = ActuatorForceRate(actuators_, delivered.front_N, lag[0]);
      lag_dot[1] = ActuatorForceRate(actuators_, delivered.rear_N, lag[1]);
      delivered = WheelForces{lag[0], lag[1]};
    } else if (actuators_.has_servo()) {
      const ServoDerivatives front =
          ServoDerivativesAt(actuators_, delivered.front_N, lag[0], lag[2]);
      const ServoDerivatives rear =
          ServoDerivativesAt(actuators_, delivered.rear_N, lag[1], lag[3]);
      lag_dot = {front.force_N_per_s, rear.force_N_per_s, front.rate_N_per_s2, rear.rate_N_per_s2};
      delivered = WheelForces{lag[0], lag[1]};
    }
    HalfCarDelivered out;
    out.forces = ApplyPhysicalFaults(regime, delivered);
    out.applied = CombineForces(out.forces, c_m_, d_m_);
    out.wheel_commands = wheel_commands;
    const double limit = actuators_.max_force_N;
    out.saturated_front = limit > 0.0 && std::abs(wheel_commands.front_N) > limit;
    out.saturated_rear = limit > 0.0 && std::abs(wheel_commands.rear_N) > limit;
    return out;
  }

  /// Both lags over a segment with the command and regime held.
  struct HeldTrajectory {
    HeldLag front, rear;
    [[gnu::always_inline]] inline State At(double tau_s) const noexcept {
      return {front.ForceAt(tau_s), rear.ForceAt(tau_s), 0.0, 0.0};
    }
    double NextKink() const noexcept { return std::min(front.RampEnd(), rear.RampEnd()); }
  };
  /// The first-order lag has a closed form under a held command (the servo, with its
  /// back-calculated rate limit, is integrated).
  bool AdvancesHeldExactly() const noexcept { return actuators_.has_lag(); }
  HeldTrajectory HoldFrom(const WheelForces& command, const FaultRegime& regime,
                          const State& lag) const noexcept {
    const WheelForces demand = Saturated(FaultyCommands(command, regime));
    return {HeldLag(actuators_, demand.front_N, lag[0]),
            HeldLag(actuators_, demand.rear_N, lag[1])};
  }

 private:
  /// The command as the faulty actuators are asked for it, per wheel.
  [[gnu::always_inline]] inline WheelForces FaultyCommands(
      const WheelForces& command, const FaultRegime& regime) const noexcept {
    if (!regime.heave.active && !regime.pitch.active) return command;
    return SplitForces(ApplyVirtualFaults(regime, CombineForces(command, c_m_, d_m_)), c_m_, d_m_);
  }
  [[gnu::always_inline]] inline WheelForces Saturated(const WheelForces& f) const noexcept {
    return {SaturateForce(actuators_, f.front_N), SaturateForce(actuators_, f.rear_N)};
  }

  ActuatorConfig actuators_;
  const FaultSchedule& faults_;
  double c_m_;
  double d_m_;
};

/// No actuator (the passive suspension): nothing is delivered, so no fault can act, and the
/// run is not even segmented at fault edges.
struct NoActuation {
  using Command = WheelForces;
  using State = std::array<double, 0>;
  struct Regime {};
  using Delivered = HalfCarDelivered;
  State InitialState() const noexcept { return {}; }
  Regime RegimeAt(double) const noexcept { return {}; }
  std::vector<double> Breakpoints(double) const { return {}; }
  HalfCarDelivered Deliver(const WheelForces&, const Regime&, const State&, State&) const noexcept {
    return {};
  }
};

/// Sensors of sampled-data control on the half car: the state, delayed by whole control
/// periods (x(t < 0) = x0), with seeded Gaussian noise and quantised (SensorConfig), in that
/// order.
class HalfCarStateSensors {
 public:
  using Reading = HalfCarState;
  /// control_period_s > 0 when sensors.delay_s > 0 (Validate(Plant, SimulationConfig)).
  HalfCarStateSensors(const SensorConfig& sensors, double control_period_s);
  void Start(const HalfCarState& x0) noexcept { delay_.Start(x0); }
  HalfCarState Measure(double t_s, const HalfCarState& x) noexcept;

 private:
  SensorNoise noise_;
  HalfCarState resolution_;
  bool quantised_;
  DelayLine<HalfCarState> delay_;
};

/// The production sensors of output feedback (vehicle_sensors.h) on the true car: each channel
/// read from the state and its derivative, delayed by whole control periods (the car at rest
/// in x0 before t = 0), plus its bias and seeded Gaussian noise, then quantised.
class HalfCarVehicleSensors {
 public:
  using Reading = VehicleReading;
  /// control_period_s > 0 (Validate(Plant, SimulationConfig) for feedback = estimated).
  HalfCarVehicleSensors(const HalfCarParams& truth, const SensorConfig& sensors,
                        double control_period_s);
  void Start(const HalfCarState& x0) noexcept;
  VehicleReading Measure(double t_s, const HalfCarState& x, const HalfCarState& x_dot) noexcept;

 private:
  HalfCarParams truth_;
  VehicleSensorConfig config_;
  SensorNoise noise_;
  DelayLine<VehicleReading> delay_;
};

/// The Kalman filter as the loop's estimator: the readings in, the 8 plant states out, and
/// the command that acts over the next period, saturated as the actuators will (the one
/// limit of the actuators the filter knows; their lag it does not).
class HalfCarKalmanEstimator {
 public:
  HalfCarKalmanEstimator(const KalmanDesign& design, const ActuatorConfig& actuators)
      : filter_(design), actuators_(actuators) {}
  void Start(const HalfCarState& x0) noexcept { filter_.Start(x0); }
  HalfCarState Estimate(double, const VehicleReading& reading) noexcept {
    return filter_.Update(reading);
  }
  void Command(const WheelForces& u) noexcept {
    filter_.Command(
        WheelForces{SaturateForce(actuators_, u.front_N), SaturateForce(actuators_, u.rear_N)});
  }

 private:
  KalmanFilter filter_;
  ActuatorConfig actuators_;
};

}  // namespace suspsim
