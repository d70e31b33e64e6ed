#include "python_controller.h"

#include <pybind11/numpy.h>

#include <algorithm>
#include <array>
#include <exception>
#include <utility>

#include <fmt/format.h>

namespace py = pybind11;

namespace suspsim::python {
namespace {

/// "module.qualname" of a function, a method or a type; builtins without the module.
std::string QualifiedName(const py::handle& obj) {
  const py::object qualname = py::getattr(obj, "__qualname__", py::none());
  if (qualname.is_none()) return {};
  const py::object module = py::getattr(obj, "__module__", py::none());
  std::string name = py::str(qualname);
  if (!module.is_none() && py::str(module).cast<std::string>() != "builtins") {
    name = fmt::format("{}.{}", py::str(module).cast<std::string>(), name);
  }
  return name;
}

/// The law as messages name it: the function, the bound method, or the callable's type.
std::string LawName(const py::object& obj, bool uses_step) {
  std::string name =
      uses_step ? QualifiedName(py::type::handle_of(obj)) + ".step" : QualifiedName(obj);
  if (name.empty() || name == ".step") name = QualifiedName(py::type::handle_of(obj));
  if (name.empty()) name = py::repr(obj).cast<std::string>();
  return fmt::format("Python controller '{}'", name);
}

std::string TypeName(const py::handle& obj) {
  return py::type::handle_of(obj).attr("__name__").cast<std::string>();
}

/// "ValueError: boom (raised at law.py:12 in step)": the exception and the innermost frame.
std::string Describe(const py::error_already_set& e) {
  std::string text = e.type().attr("__name__").cast<std::string>();
  const std::string value = py::str(e.value());
  if (!value.empty()) text += ": " + value;
  py::object tb = e.trace();
  if (!tb.is_none()) {
    while (!tb.attr("tb_next").is_none()) tb = tb.attr("tb_next");
    const py::object code = tb.attr("tb_frame").attr("f_code");
    text += fmt::format(
        " (raised at {}:{} in {})", py::str(code.attr("co_filename")).cast<std::string>(),
        tb.attr("tb_lineno").cast<int>(), py::str(code.attr("co_name")).cast<std::string>());
  }
  return text;
}

constexpr const char* kExpected = "expected 2 forces [front, rear] in N";

/// The two forces of the law's result, or false with `error` naming what is wrong. Needs the GIL.
bool ToForces(const py::handle& result, WheelForces& forces, std::string& error) {
  if (PyUnicode_Check(result.ptr()) || PyBytes_Check(result.ptr()) ||
      PySequence_Check(result.ptr()) == 0) {
    error = fmt::format("returned {} ({}); {}", TypeName(result),
                        py::repr(result).cast<std::string>(), kExpected);
    return false;
  }
  const Py_ssize_t n = PySequence_Size(result.ptr());
  if (n < 0) throw py::error_already_set();
  if (n != 2) {
    error = fmt::format("returned a {} of {} value{}; {}", TypeName(result), n, n == 1 ? "" : "s",
                        kExpected);
    return false;
  }
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(result);
  constexpr std::array<const char*, 2> kWhich{"front", "rear"};
  std::array<double, 2> value{};
  for (std::size_t i = 0; i < 2; ++i) {
    const py::object item = seq[i];
    // bools are ints to Python but certainly not forces
    const bool number = PyFloat_Check(item.ptr()) != 0 || PyLong_Check(item.ptr()) != 0 ||
                        PyObject_HasAttrString(item.ptr(), "__float__") != 0;
    if (PyBool_Check(item.ptr()) || !number) {
      error = fmt::format("returned a {} force of type {} ({}); {}", kWhich[i], TypeName(item),
                          py::repr(item).cast<std::string>(), kExpected);
      return false;
    }
    value[i] = PyFloat_AsDouble(item.ptr());
    if (value[i] == -1.0 && PyErr_Occurred() != nullptr) throw py::error_already_set();
  }
  forces.front_N = value[0];
  forces.rear_N = value[1];
  return true;  // a non-finite force is the ExternalController's to report
}

bool IsBaseExceptionOnly(const py::error_already_set& e) {
  // KeyboardInterrupt, SystemExit, GeneratorExit: asks to stop the script, not a failed law
  return !e.matches(PyExc_Exception);
}

}  // namespace

bool IsPythonLaw(const py::handle& obj) {
  return py::hasattr(obj, "step") || PyCallable_Check(obj.ptr()) != 0;
}

PythonLaw::PythonLaw(const py::object& obj, std::atomic<bool>* interrupted)
    : interrupted_(interrupted) {
  if (PyType_Check(obj.ptr())) {
    throw py::type_error(
        fmt::format("controller={}: a class; pass an instance (controller={}()) or a function",
                    QualifiedName(obj), py::str(obj.attr("__name__")).cast<std::string>()));
  }
  const bool uses_step = py::hasattr(obj, "step");
  step_ = uses_step ? obj.attr("step") : obj;
  if (PyCallable_Check(step_.ptr()) == 0) {
    throw py::type_error(fmt::format("controller: {}.step is not callable", TypeName(obj)));
  }
  // pybind11's numpy glue initialises function-local statics on first use, importing numpy
  // under their guard; the first Step of a sweep's thread would then wait on that guard while
  // holding the GIL the importing thread needs. Made here, in the caller's thread, they are
  // ready before any sweep thread steps.
  static_cast<void>(py::array_t<double>(static_cast<py::ssize_t>(HalfCarState{}.size())));
  reset_ = py::getattr(obj, "reset", py::none());
  if (!reset_.is_none() && PyCallable_Check(reset_.ptr()) == 0) reset_ = py::none();
  name_ = LawName(obj, uses_step);
}

PythonLaw::~PythonLaw() {
  const py::gil_scoped_acquire gil;
  interrupt_.reset();
  step_ = py::object();
  reset_ = py::object();
}

bool PythonLaw::Step(double t_s, const HalfCarState& x, const RoadInput&, WheelForces& forces,
                     std::string& error) noexcept {
  try {
    const py::gil_scoped_acquire gil;
    try {
      py::array_t<double> y(static_cast<py::ssize_t>(x.size()));
      std::copy(x.begin(), x.end(), y.mutable_data());
      const py::object result = step_(t_s, std::move(y));
      return ToForces(result, forces, error);
    } catch (py::error_already_set& e) {
      error = Describe(e);
      if (IsBaseExceptionOnly(e) && !interrupt_) {
        interrupt_.emplace(std::move(e));
        if (interrupted_ != nullptr) interrupted_->store(true);
      }
      return false;
    }
  } catch (const std::exception& e) {  // out of memory, a failed conversion in the message
    try {
      error = fmt::format("error in the Python call: {}", e.what());
    } catch (...) {
    }
    return false;
  } catch (...) {
    return false;
  }
}

void PythonLaw::Reset() {
  const py::gil_scoped_acquire gil;
  interrupt_.reset();
  if (!reset_.is_none()) reset_();
}

void PythonLaw::RaisePendingInterrupt() {
  if (!interrupt_) return;
  // a KeyboardInterrupt or SystemExit caught in Step goes on to the caller; the kept object is
  // the exception (error_already_set holds the Python error), rethrown as it was raised
  py::error_already_set e = std::move(*interrupt_);
  interrupt_.reset();
  throw e;  // NOLINT(misc-throw-by-value-catch-by-reference): a value, moved out
}

}  // namespace suspsim::python
