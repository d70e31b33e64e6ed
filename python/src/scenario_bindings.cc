// The Scenario class: load, inspect and change any value by its dotted file key.

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <string>
#include <variant>

#include "bindings.h"
#include "suspsim/io/scenario_edit.h"
#include "suspsim/io/scenario_io.h"
#include "suspsim/scenario/scenario.h"

namespace py = pybind11;

namespace suspsim::python {
namespace {

/// A Python value as a ScenarioValue: str stays text, int and float become a number. bool is
/// refused (True would silently be 1.0).
ScenarioValue ToScenarioValue(const py::handle& value, const std::string& key) {
  if (py::isinstance<py::bool_>(value)) {
    throw py::type_error(key + ": a bool is not a scenario value; pass a number or a string");
  }
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) {
    return value.cast<double>();
  }
  throw py::type_error(key + ": a scenario value is a number (int, float) or a string, not " +
                       std::string(py::str(value.get_type().attr("__name__"))));
}

py::object ToPython(const ScenarioValue& v) {
  if (const double* d = std::get_if<double>(&v)) return py::float_(*d);
  return py::str(std::get<std::string>(v));
}

void Set(Scenario& s, const std::string& key, const py::handle& value) {
  SetScenarioValue(s, key, ToScenarioValue(value, key));
}

bool Contains(const Scenario& s, const std::string& key) {
  for (const std::string& k : ScenarioKeys(s)) {
    if (k == key) return true;
  }
  return false;
}

}  // namespace

void BindScenario(py::module_& m) {
  py::class_<Scenario>(m, "Scenario",
                       "Every value of one run; keys are the dotted keys of a scenario file "
                       "(docs/scenario_format.md), e.g. 'plant.truth.sprung_mass_kg'.")
      .def_readwrite("name", &Scenario::name)
      .def_readwrite("description", &Scenario::description)
      .def("keys", &ScenarioKeys, "Every settable key, in file order.")
      .def(
          "get",
          [](const Scenario& s, const std::string& key) {
            return ToPython(GetScenarioValue(s, key));
          },
          py::arg("key"), "The value of a key (float, or str for text and choice keys).")
      .def("set", &Set, py::arg("key"), py::arg("value"),
           "Sets one value (a number, or a str for text and choice keys); drops its provenance.")
      .def("__getitem__", [](const Scenario& s,
                             const std::string& key) { return ToPython(GetScenarioValue(s, key)); })
      .def("__setitem__", &Set)
      .def("__contains__", &Contains)
      .def("__iter__", [](const Scenario& s) { return py::iter(py::cast(ScenarioKeys(s))); })
      .def("__len__", [](const Scenario& s) { return ScenarioKeys(s).size(); })
      .def(
          "validate", [](const Scenario& s) { Validate(s); },
          "Raises ValueError naming the field when a value is out of range.")
      .def("dump", &SaveScenarioToString, "The fully resolved scenario as TOML (`suspsim dump`).")
      .def("copy", [](const Scenario& s) { return Scenario(s); })
      .def("__copy__", [](const Scenario& s) { return Scenario(s); })
      .def("__deepcopy__", [](const Scenario& s, const py::dict&) { return Scenario(s); })
      .def("__eq__", [](const Scenario& a, const Scenario& b) { return a == b; })
      .def_property_readonly("provenance", [](const Scenario& s) { return s.provenance; })
      .def("__repr__", [](const Scenario& s) { return "<suspsim.Scenario '" + s.name + "'>"; });

  m.def(
      "builtin_scenario", [](const std::string& name) { return BuiltinScenario(name); },
      py::arg("name"), "A built-in scenario by name (e.g. 'paper').");
  m.def("scenario_names", [] {
    std::vector<std::string> names;
    for (auto n : BuiltinScenarioNames()) names.emplace_back(n);
    return names;
  });
  m.def("load_scenario", &LoadScenarioFile, py::arg("path"),
        "Loads and validates a TOML scenario file; raises ScenarioError (FILE:LINE: key: ...).");
  m.def(
      "load_scenario_string",
      [](const std::string& toml, const std::string& source) {
        return LoadScenarioString(toml, source);
      },
      py::arg("toml"), py::arg("source_name") = "<string>");
  m.def(
      "resolve_scenario", [](const std::string& s) { return ResolveScenario(s); },
      py::arg("name_or_file"), "A built-in name or a .toml file, as `suspsim run` takes.");
}

}  // namespace suspsim::python
