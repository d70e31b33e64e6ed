"""suspsim: half-car active suspension simulator (Python interface).

    import suspsim
    s = suspsim.scenario("paper")                 # a built-in name or a .toml file
    s["plant.truth.sprung_mass_kg"] = 1400.0      # any key of docs/scenario_format.md
    r = suspsim.simulate(s, controller="back-ppf", fault=True)
    r["z_s_m"]                                    # numpy array, one value per logged sample
    r.metrics["0-15s"]["rms_zs_ddot_m_per_s2"]    # metrics per window
    r.status["ok"]

Errors raise with the message `suspsim run` prints: suspsim.ScenarioError (a ValueError) for
scenario files and keys, ValueError for bad values, names and options.
"""

import json as _json

from . import _suspsim
from ._suspsim import (  # noqa: F401  (re-exported)
    Scenario,
    ScenarioError,
    controller_names,
    scenario_names,
    trajectory_columns,
)

__version__ = _suspsim.__version__

__all__ = [
    "Scenario", "ScenarioError", "Result", "PaperResult", "SweepResult", "scenario", "load_scenario",
    "load_scenario_string", "simulate", "paper", "sweep", "controller_names", "scenario_names",
    "trajectory_columns",
]


class Result:
    """One finished run: every trajectory CSV column as a numpy array and the run summary.

    r["z_s_m"], r.columns (CSV header order), r.metrics (window -> field -> value),
    r.status (reason, ok, t_s, message, steps, rhs_evaluations), r.envelope_exits,
    r.summary (the dict of `suspsim run`'s summary.json), r.scenario_toml.
    """

    def __init__(self, raw):
        self._arrays = raw["arrays"]
        self.columns = list(raw["columns"])
        self.metrics = raw["metrics"]
        self.status = raw["status"]
        self.envelope_exits = raw["envelope_exits"]
        self.scenario_toml = raw["scenario_toml"]
        self._summary_json = raw["summary_json"]

    def __getitem__(self, column):
        try:
            return self._arrays[column]
        except KeyError:
            raise KeyError(f"{column!r}: no such column; columns: {', '.join(self.columns)}") from None

    def __contains__(self, column):
        return column in self._arrays

    def __iter__(self):
        return iter(self.columns)

    def __len__(self):
        return len(self._arrays["t_s"])

    @property
    def summary(self):
        return _json.loads(self._summary_json)

    def to_dict(self):
        """{column: numpy array} in CSV order (e.g. for pandas.DataFrame(r.to_dict()))."""
        return {c: self._arrays[c] for c in self.columns}

    def __repr__(self):
        return (f"<suspsim.Result {len(self)} samples, {len(self.columns)} columns, "
                f"status {self.status['reason']}>")


class PaperResult:
    """The paper reproduction: .summary (summary.json as a dict), .markdown, .csv, and
    .cases, a dict from case stem ("back-ppf_fault-on") to Result."""

    def __init__(self, raw):
        self.summary = _json.loads(raw["summary_json"])
        self.markdown = raw["summary_markdown"]
        self.csv = raw["summary_csv"]
        self.cases = {stem: Result(r) for stem, r in raw["cases"].items()}

    def __repr__(self):
        return f"<suspsim.PaperResult {len(self.cases)} cases>"


def scenario(name_or_file="paper"):
    """A built-in scenario (suspsim.scenario_names()) or a .toml file, as `suspsim run` takes."""
    return _suspsim.resolve_scenario(str(name_or_file))


def load_scenario(path):
    """Loads and validates a scenario file; raises ScenarioError "FILE:LINE: key: ..."."""
    return _suspsim.load_scenario(str(path))


def load_scenario_string(toml, source_name="<string>"):
    """A scenario from TOML text; source_name names it in error messages."""
    return _suspsim.load_scenario_string(toml, source_name)


def simulate(scenario="paper", controller=None, fault=None, out_dir=None):
    """Validates and simulates one run, as `suspsim run [FILE] --controller NAME --fault on|off
    [--out DIR]`: controller replaces the scenario's, fault=False removes its faults, fault=True
    requires some, None keeps the scenario's. With out_dir, writes trajectory.csv, summary.json and
    scenario.toml there. A run that stops early (NaN, step-size collapse, time budget) is not an
    exception: see result.status. Returns a Result.

    controller may also be your own law in Python: a function f(t, y) -> [front, rear] or an
    object with step(t, y) (and optionally reset(), called before each run); t in s, y the 8
    measured states (numpy array), the two actuator forces in N. A law that raises or returns
    something else than 2 finite numbers stops the run with status "controller_error"
    (docs/python.md, "Your controller in Python")."""
    if isinstance(scenario, str):
        scenario = _suspsim.resolve_scenario(scenario)
    if fault is not None and not isinstance(fault, bool):
        raise TypeError("fault must be True, False or None")
    out = None if out_dir is None else str(out_dir)
    return Result(_suspsim.simulate(scenario, controller, fault, out))


def paper(out_dir=None, figures=False, scenario=None, html=False):
    """Runs every controller with the fault off and on on the `paper` scenario (or `scenario`),
    as `suspsim paper`; with out_dir writes summary.{md,csv,json}, scenario.toml and runs/*.csv
    there (with figures=True also figures 3-11 via gnuplot, with html=True the interactive
    report.html of docs/report.md). Returns a PaperResult."""
    out = None if out_dir is None else str(out_dir)
    return PaperResult(_suspsim.run_paper(scenario, out, figures, html))


class SweepResult:
    """The runs of a study: .runs, one dict per run in run order ({"run", "draw", "grid_point",
    "values": {key: value}, "cases": {"afppf/fault-on": {"status", "cause", "t_end_s",
    "metrics", "envelope_exit_heave_s", ...}}}), .runs_csv (the runs.csv text of
    `suspsim sweep`), .varied_keys, .name."""

    def __init__(self, raw):
        self.name = raw["name"]
        self.varied_keys = list(raw["varied_keys"])
        self.runs = raw["runs"]
        self.runs_csv = raw["runs_csv"]

    def __len__(self):
        return len(self.runs)

    def __repr__(self):
        return f"<suspsim.SweepResult '{self.name}': {len(self.runs)} runs>"


def sweep(study, threads=0, draws=None, controller=None, name="python"):
    """Every run of a study (docs/sweeps.md): a study file path, or the TOML text itself, on
    `threads` threads (0: all cores); draws replaces the study's number of draws (`--draws`).

    controller: a Python law (as for simulate()) that joins the study's controllers as
    `name`, with one case per fault setting of the study. Every case of every run gets its
    own instance: a class is called with no arguments, anything else is copied with
    copy.deepcopy, and reset() is called before the run. The Python calls hold the GIL, so a
    Python law's runs do not run in parallel with each other.

    Raises ScenarioError for a bad study. Returns a SweepResult (no files are written; use
    `suspsim sweep` for the output folder, resuming and figures)."""
    if not hasattr(_suspsim, "sweep"):
        raise NotImplementedError("suspsim.sweep: this build has no sweep engine (suspsim/sweep/)")
    return SweepResult(_suspsim.sweep(str(study), threads, draws, controller, name))
