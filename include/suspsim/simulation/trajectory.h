#pragma once
/// @file trajectory.h
/// The half car's logged sample, the consumers the built-in simulation streams it to, and the
/// stored trajectory (the consumer that keeps every sample).

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "suspsim/base/blocks.h"
#include "suspsim/control/controller.h"
#include "suspsim/vehicle/half_car.h"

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
  double stop_front_N{};  ///< the front end stop's force (PlantPhysics), positive pulls down
  double stop_rear_N{};
  bool airborne_front{false};  ///< unilateral tire contact: the front wheel is off the road
  bool airborne_rear{false};
  /// The state the controller was given at the last control instant (the estimate of output
  /// feedback; the reading with state feedback); zero in continuous-time control.
  HalfCarState given{};
};

/// Whether the state, the accelerations, the command and the signals are all finite (the loop
/// stops with Termination::kNonFinite at the first sample that is not).
bool IsFinite(const Sample& s) noexcept;

struct Trajectory {
  std::vector<Sample> samples;
  std::vector<std::string> signal_names;  ///< names of the meaningful Sample::signals entries
};

/// A consumer of the half car's samples behind one virtual call per logged sample (not per
/// right-hand side), so that the built-in simulation (simulator.h) is compiled once for any
/// set of consumers.
class SampleSink {
 public:
  virtual ~SampleSink() = default;
  virtual void Begin(const StreamInfo& info) = 0;
  virtual void Consume(const Sample& s) = 0;
};

/// Keeps every sample: the whole trajectory in memory (Python, figures, tests).
class TrajectoryRecorder final : public SampleSink {
 public:
  explicit TrajectoryRecorder(Trajectory& out) noexcept : out_(out) {}
  void Begin(const StreamInfo& info) override;
  void Consume(const Sample& s) override { out_.samples.push_back(s); }

 private:
  Trajectory& out_;
};

/// Hands every sample to each of several sinks, in order.
class SampleFanout final : public SampleSink {
 public:
  explicit SampleFanout(std::vector<SampleSink*> sinks) noexcept : sinks_(std::move(sinks)) {}
  void Begin(const StreamInfo& info) override {
    for (SampleSink* k : sinks_) k->Begin(info);
  }
  void Consume(const Sample& s) override {
    for (SampleSink* k : sinks_) k->Consume(s);
  }

 private:
  std::vector<SampleSink*> sinks_;
};

}  // namespace suspsim
