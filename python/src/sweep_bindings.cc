// sweep(): the runs of a study (`suspsim sweep`, include/suspsim/sweep/), in parallel threads.
// Compiled only when the sweep engine's headers are present.

#include "bindings.h"

#if __has_include("suspsim/sweep/engine.h")

#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "python_controller.h"
#include "result_dict.h"
#include "suspsim/sweep/engine.h"
#include "suspsim/sweep/runs_csv.h"
#include "suspsim/sweep/study.h"

namespace py = pybind11;

namespace suspsim::python {
namespace {

py::object Value(const ScenarioValue& v) {
  if (const double* d = std::get_if<double>(&v)) return py::float_(*d);
  return py::str(std::get<std::string>(v));
}

py::dict RunDict(const sweep::RunResult& r) {
  py::dict values;
  for (const auto& [key, value] : r.point.values) values[py::str(key)] = Value(value);
  py::dict cases;
  for (const sweep::CaseResult& c : r.cases) {
    py::dict d;
    d["status"] = c.status;
    d["cause"] = c.cause;
    d["t_end_s"] = c.t_end_s;
    d["metrics"] = c.has_report ? MetricsDict(c.report) : py::dict();
    d["envelope_exit_heave_s"] = c.envelope_exit_heave_s;
    d["envelope_exit_pitch_s"] = c.envelope_exit_pitch_s;
    d["envelope_worst_ratio"] = c.envelope_worst_ratio;
    cases[py::str(sweep::CaseName(c.study_case))] = d;
  }
  py::dict d;
  d["run"] = r.point.run;
  d["draw"] = r.point.draw;
  d["grid_point"] = r.point.grid_point;
  d["values"] = values;
  d["cases"] = cases;
  return d;
}

/// The instances of a Python controller in a sweep, one per case of each run: a class is
/// called, any other law is copied with copy.deepcopy (a function copies to itself), so that
/// no two simulations share a law's state.
///
/// One case with a Python law runs at a time (the lane): two threads stepping Python laws
/// would hand the GIL back and forth at every control instant, and a thread that misses the
/// hand-off waits for the interpreter's switch interval (5 ms). With the lane, the other
/// threads do the built-in cases meanwhile.
class PythonLawFactory {
  /// A Python thread state for a sweep thread, kept for one case without holding the GIL.
  /// Without it, each step's GIL acquisition in a thread Python does not know creates a
  /// thread state and deletes it again (16 us per control instant, measured).
  struct ThreadStateForTheCase {
    py::gil_scoped_acquire made;      // a thread state for this thread, kept ...
    py::gil_scoped_release released;  // ... while the GIL is free; destroyed in reverse order
  };

 public:
  explicit PythonLawFactory(py::object prototype)
      : prototype_(std::move(prototype)), is_class_(PyType_Check(prototype_.ptr()) != 0) {}
  ~PythonLawFactory() {
    const py::gil_scoped_acquire gil;
    interrupt_.reset();
    prototype_ = py::object();
  }
  PythonLawFactory(const PythonLawFactory&) = delete;
  PythonLawFactory& operator=(const PythonLawFactory&) = delete;

  /// A fresh, reset instance that holds the lane until the case drops it. Called without the
  /// GIL; the instance must be released on the same thread, without the GIL (the engine does:
  /// RunCase owns it). A Python exception becomes std::runtime_error with its text (the case
  /// is then reported invalid with that cause).
  std::shared_ptr<ExternalLaw> Make() {
    std::unique_lock lane(lane_);  // before the GIL: the lane's holder needs the GIL to finish
    auto thread_state = std::make_unique<ThreadStateForTheCase>();
    std::unique_ptr<PythonLaw> law;
    {
      const py::gil_scoped_acquire gil;
      try {
        law = MakeWithGil();
      } catch (py::error_already_set& e) {
        // Ctrl-C or sys.exit() in __init__, the copy or reset(): the sweep stops and raises it
        const std::string what = e.what();
        if (!e.matches(PyExc_Exception)) {
          if (!interrupt_) interrupt_.emplace(std::move(e));
          interrupted_.store(true);
        }
        throw std::runtime_error(fmt::format("Python controller: {}", what));
      }
    }
    // built without the GIL: the deleter, which also runs when this allocation fails, takes it
    return {law.release(), [this, held = std::move(lane),
                            state = std::move(thread_state)](ExternalLaw* done) mutable {
              Drop(static_cast<PythonLaw*>(done));
              state.reset();
              held.unlock();
            }};
  }

  /// Makes one instance in the caller's thread, with the GIL: a law that cannot be made
  /// raises its Python exception there, before any run.
  void Check() { MakeWithGil(); }

  /// Whether a law asked to stop the script (KeyboardInterrupt, SystemExit): the sweep stops.
  bool Interrupted() const noexcept { return interrupted_.load(); }

  /// Re-raises the first interrupt a law kept. Needs the GIL.
  void RaisePendingInterrupt() {
    if (!interrupt_) return;
    py::error_already_set e = std::move(*interrupt_);
    interrupt_.reset();
    throw e;  // NOLINT(misc-throw-by-value-catch-by-reference): a value, moved out
  }

 private:
  std::unique_ptr<PythonLaw> MakeWithGil() {
    py::object obj =
        is_class_ ? prototype_() : py::module_::import("copy").attr("deepcopy")(prototype_);
    auto law = std::make_unique<PythonLaw>(obj, &interrupted_);
    law->Reset();
    return law;
  }

  /// Keeps the law's interrupt, if it is the first, and deletes the law.
  void Drop(PythonLaw* law) noexcept {
    const py::gil_scoped_acquire gil;
    std::optional<py::error_already_set> interrupt = law->TakeInterrupt();
    if (interrupt && !interrupt_) interrupt_ = std::move(interrupt);
    delete law;  // NOLINT(cppcoreguidelines-owning-memory): the shared_ptr's deleter
  }

  py::object prototype_;
  bool is_class_;
  std::mutex lane_;
  std::atomic<bool> interrupted_{false};
  std::optional<py::error_already_set> interrupt_;  // under the GIL
};

/// `study` is a study file path, or TOML text when it contains a newline; `controller` a
/// Python law that joins the study's controllers under `name`.
py::dict Sweep(const std::string& study_ref, int threads, std::optional<long> draws,
               const py::object& controller, const std::string& name) {
  sweep::Study study = study_ref.find('\n') != std::string::npos
                           ? sweep::LoadStudyString(study_ref, "<string>")
                           : sweep::LoadStudyFile(study_ref);
  if (draws) sweep::SetDraws(study, *draws);
  std::shared_ptr<PythonLawFactory> factory;
  if (!controller.is_none()) {
    if (!IsPythonLaw(controller)) {
      throw py::type_error(fmt::format(
          "controller must be a function f(t, y) -> [front, rear], an object with step(t, y) "
          "or a class of such objects; got {}",
          py::type::handle_of(controller).attr("__name__").cast<std::string>()));
    }
    factory = std::make_shared<PythonLawFactory>(controller);
    factory->Check();
    sweep::AddExternalContender(study, {name, [factory] { return factory->Make(); }});
  }
  std::vector<long> runs(static_cast<std::size_t>(study.NumRuns()));
  std::iota(runs.begin(), runs.end(), 0L);
  std::vector<sweep::RunResult> results;
  {
    py::gil_scoped_release release;
    sweep::RunSweep(study, runs, threads, [&](sweep::RunResult&& r) {
      results.push_back(std::move(r));
      return factory == nullptr || !factory->Interrupted();
    });
  }
  if (factory) factory->RaisePendingInterrupt();
  std::sort(results.begin(), results.end(),
            [](const auto& a, const auto& b) { return a.point.run < b.point.run; });
  std::string csv = sweep::RunsCsvHeader(study);
  py::list out;
  for (const sweep::RunResult& r : results) {
    csv += sweep::RunsCsvRows(study, r);
    out.append(RunDict(r));
  }
  py::dict d;
  d["name"] = study.name;
  d["varied_keys"] = study.VariedKeys();
  d["runs"] = out;
  d["runs_csv"] = csv;
  return d;
}

}  // namespace

void BindSweep(py::module_& m) {
  m.def("sweep", &Sweep, py::arg("study"), py::arg("threads") = 0, py::arg("draws") = py::none(),
        py::arg("controller") = py::none(), py::arg("name") = "python",
        "Every run of a study file (or TOML text) on `threads` threads (0: all cores), with a "
        "Python controller as one more contender when `controller` is given.");
}

}  // namespace suspsim::python

#else

namespace suspsim::python {
void BindSweep(pybind11::module_&) {}  // no suspsim/sweep/engine.h here: no sweep()
}  // namespace suspsim::python

#endif
