#pragma once
/// @file external_controller.h
/// A control law from outside suspsim (a plugin library, a Python object) in the Controller
/// concept. The law steps from the measurement to the two actuator forces and may fail; the
/// first failure (an error it reports, or a non-finite force) is kept with its time, every later
/// command is NaN, and the loop stops with status controller_error and that message.
///
/// The law is called wherever the loop computes the controller: once per control instant with
/// sampled-data control, at every integrator stage in continuous-time control (where only a
/// law without memory gives a meaningful result: see plugin.h).

#include <memory>
#include <optional>
#include <string>

#include "suspsim/control/controller.h"

namespace suspsim {

/// The interface an outside law implements.
class ExternalLaw {
 public:
  virtual ~ExternalLaw() = default;
  /// The forces at (t, x, road); false with `error` set on failure.
  virtual bool Step(double t_s, const HalfCarState& x, const RoadInput& road, WheelForces& forces,
                    std::string& error) noexcept = 0;
  /// Back to the state right after construction.
  virtual void Reset() = 0;
  /// How messages name the law ("plugin 'libskyhook.so'", "Python controller").
  virtual std::string Name() const = 0;
};

struct ControllerFailure {
  double t_s{};
  std::string message;  ///< names the law, the time and the cause
};

class ExternalController {
 public:
  using State = std::array<double, 0>;
  using Measurement = suspsim::Measurement;
  /// Throws std::invalid_argument on a null law or bad nominal parameters.
  ExternalController(std::shared_ptr<ExternalLaw> law, const HalfCarParams& nominal);
  State InitialState() const noexcept { return {}; }
  /// Signals: force_front_N, force_rear_N (what the law returned).
  ControlOutput Compute(const Measurement& y, const State& s, State& s_dot) const noexcept;
  std::span<const std::string_view> SignalNames() const noexcept;
  std::span<const std::string_view> StateNames() const noexcept { return {}; }
  const HalfCarParams& nominal() const noexcept { return nominal_; }

  /// The first failure, or nullptr.
  const ControllerFailure* Failure() const noexcept {
    return failure_->has_value() ? &**failure_ : nullptr;
  }
  /// Resets the law and forgets a failure.
  void Reset();

 private:
  std::shared_ptr<ExternalLaw> law_;
  HalfCarParams nominal_;
  /// Shared by copies, like the law: the loop asks the copy it holds.
  std::shared_ptr<std::optional<ControllerFailure>> failure_;
};

}  // namespace suspsim
