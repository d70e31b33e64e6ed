#include "suspsim/simulation/simulator.h"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <variant>

#include "suspsim/simulation/closed_loop.h"
#include "suspsim/simulation/half_car_blocks.h"

namespace suspsim {
namespace {

/// The blocks of one built-in controller: its allocation and actuation, and the sensors of
/// sampled-data control: the state (full-state feedback) or, for an actuated controller with
/// sensors.feedback = estimated, the production sensors and the Kalman filter designed on the
/// controller's nominal parameters.
template <class C, class Allocation, class Actuation>
SimulationStatus SimulateWith(const Plant& plant, const C& controller, const Allocation& allocation,
                              const Actuation& actuation, const SimulationConfig& config,
                              const HalfCarState& x0, SampleSink& sink,
                              const HalfCarParams* nominal = nullptr) {
  const HalfCarPlant vehicle(plant.truth, plant.arms, plant.road, plant.physics);
  if (nominal != nullptr && plant.sensors.feedback == Feedback::kEstimated) {
    const KalmanDesign design =
        DesignKalman(*nominal, plant.sensors.vehicle, plant.estimator, config.control_period_s);
    HalfCarVehicleSensors sensors(plant.truth, plant.sensors, config.control_period_s);
    HalfCarKalmanEstimator estimator(design, plant.actuators);
    return SimulateClosedLoop(vehicle, controller, allocation, actuation, sensors, estimator,
                              config, x0, sink);
  }
  HalfCarStateSensors sensors(plant.sensors, config.control_period_s);
  StateFeedback<HalfCarState> estimator;
  return SimulateClosedLoop(vehicle, controller, allocation, actuation, sensors, estimator, config,
                            x0, sink);
}

}  // namespace

bool IsFinite(const Sample& s) noexcept {
  return detail::AllFinite(s.x) && std::isfinite(s.zs_ddot_m_per_s2) &&
         std::isfinite(s.pitch_ddot_rad_per_s2) && std::isfinite(s.commanded.heave_N) &&
         std::isfinite(s.commanded.pitch_Nm) && detail::AllFinite(s.signals);
}

void TrajectoryRecorder::Begin(const StreamInfo& info) {
  // The vector grows from at most 2^20 samples, so that a run that stops early does not hold
  // memory it never fills (the cap on what a run may log is in Validate(SimulationConfig)).
  constexpr long long kReservedSamples = 1 << 20;
  out_.samples.reserve(static_cast<std::size_t>(std::min(info.num_samples, kReservedSamples)));
  out_.signal_names.assign(info.signal_names.begin(), info.signal_names.end());
}

SimulationStatus Simulate(const Plant& plant, const AnyController& controller,
                          const SimulationConfig& config, const HalfCarState& x0,
                          SampleSink& sink) {
  Validate(plant, config);
  return std::visit(
      [&](const auto& c) {
        using C = std::decay_t<decltype(c)>;
        if constexpr (!kDrivesActuators<C>) {
          return SimulateWith(plant, c, NoAllocation{}, NoActuation{}, config, x0, sink);
        } else {
          const HalfCarParams& nominal = c.nominal();
          const NominalSplit split{nominal.cg_to_front_axle_m, nominal.cg_to_rear_axle_m};
          const HalfCarActuation actuation(plant.actuators, plant.faults, plant.truth);
          return SimulateWith(plant, c, split, actuation, config, x0, sink, &nominal);
        }
      },
      controller);
}

SimulationResult Simulate(const Plant& plant, const AnyController& controller,
                          const SimulationConfig& config, const HalfCarState& x0) {
  ValidateKeptTrajectory(config);
  SimulationResult result;
  TrajectoryRecorder recorder(result.trajectory);
  result.status = Simulate(plant, controller, config, x0, recorder);
  return result;
}

}  // namespace suspsim
