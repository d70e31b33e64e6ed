#pragma once
// A control law written in Python, run by the simulation loop as an outside law
// (ExternalController): a callable f(t, y) -> [front, rear] or an object with step(t, y) and
// optionally reset(). The loop runs without the GIL; each Step takes it for the one call.

#include <pybind11/pybind11.h>

#include <atomic>
#include <optional>
#include <string>
#include <utility>

#include "suspsim/control/controllers/external_controller.h"

namespace suspsim::python {

class PythonLaw final : public ExternalLaw {
 public:
  /// Takes obj.step when obj has one, else obj itself when it is callable; throws
  /// py::type_error otherwise (and for a class instead of an instance). Needs the GIL.
  /// `interrupted`, when given, is set when the law raises KeyboardInterrupt or SystemExit
  /// (a sweep's many instances share one flag, read without the GIL).
  explicit PythonLaw(const pybind11::object& obj, std::atomic<bool>* interrupted = nullptr);
  /// Takes the GIL to drop the references: the last owner may be a thread without it.
  ~PythonLaw() override;
  PythonLaw(const PythonLaw&) = delete;
  PythonLaw& operator=(const PythonLaw&) = delete;

  /// Calls the law with t (s) and y, a new float64 array of the 8 states (so that a law may
  /// keep it); the result must be 2 numbers. A Python exception, a result of another shape or
  /// a value that is not a number is an error naming the cause; nothing is thrown.
  bool Step(double t_s, const HalfCarState& x, const RoadInput& road, WheelForces& forces,
            std::string& error) noexcept override;
  /// Calls obj.reset() when it has one; its exception propagates (py::error_already_set).
  void Reset() override;
  /// "Python controller 'module.qualname'" (computed once: the loop asks without the GIL).
  std::string Name() const override { return name_; }

  /// A KeyboardInterrupt or SystemExit the law raised: the loop stops with controller_error,
  /// and the caller re-raises this after the run so that Ctrl-C still interrupts the script.
  /// Needs the GIL.
  void RaisePendingInterrupt();
  /// The kept interrupt, handed over (none when the law raised none). Needs the GIL.
  std::optional<pybind11::error_already_set> TakeInterrupt() {
    return std::exchange(interrupt_, {});
  }

 private:
  pybind11::object step_;
  pybind11::object reset_;  // None when the law has no reset()
  std::string name_;
  std::optional<pybind11::error_already_set> interrupt_;
  std::atomic<bool>* interrupted_{nullptr};
};

/// Whether `obj` is meant as a Python controller (not a name): callable or with a step().
bool IsPythonLaw(const pybind11::handle& obj);

}  // namespace suspsim::python
