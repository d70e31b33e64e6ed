"""suspsim.sweep(): the study engine of `suspsim sweep` from Python."""
import csv
import io

import pytest

import suspsim
from conftest import SOURCE_DIR, run_cli

QUICK = SOURCE_DIR / "studies" / "quick.toml"

pytestmark = pytest.mark.skipif(not hasattr(suspsim._suspsim, "sweep"),
                                reason="built without the sweep engine")


def test_quick_study_runs_and_matches_runs_csv_shape():
    r = suspsim.sweep(QUICK, threads=2, draws=2)
    assert len(r) == 2 * 2  # 2 road amplitudes x 2 draws
    assert [run["run"] for run in r.runs] == list(range(len(r)))
    first = r.runs[0]
    assert set(first["values"]) == set(r.varied_keys)
    assert "afppf/fault-on" in first["cases"]
    case = first["cases"]["afppf/fault-on"]
    assert case["status"] == "reached_end"
    assert case["metrics"]["0-2s"]["rms_zs_ddot_m_per_s2"] > 0
    rows = list(csv.reader(io.StringIO(r.runs_csv)))
    assert len(rows) == 1 + len(r) * 6  # header + one row per case


def test_bad_study_raises_with_the_loader_message():
    with pytest.raises(suspsim.ScenarioError, match="no_such"):
        suspsim.sweep('name = "s"\nscenario = "paper"\n[set]\n"plant.truth.no_such" = 1.0\n')


def test_sweep_values_equal_cli_runs_csv(cli, tmp_path):
    code, _, err = run_cli(cli, "sweep", QUICK, "--draws", "2", "--out", tmp_path / "cli",
                           "--no-figures", "--quiet")
    assert code == 0, f"suspsim sweep exited {code}: {err[:400]}"
    cli_csv = (tmp_path / "cli" / "runs.csv").read_text()
    mine = suspsim.sweep(QUICK, threads=2, draws=2).runs_csv
    # Rows are appended as runs finish, so their order depends on the threads; their values
    # depend only on the study seed and the run index, so the sorted rows are equal text.
    cli_lines = cli_csv.splitlines()
    my_lines = mine.splitlines()
    assert my_lines[0] == cli_lines[0]
    assert len(cli_lines) == 1 + 2 * 2 * 6  # header + (2 amplitudes x 2 draws) x 6 cases
    assert sorted(my_lines[1:]) == sorted(cli_lines[1:])


# ---- a Python controller in a sweep ---------------------------------------------------------

C_M, D_M = 1.2, 1.5       # the paper's nominal axle distances (m)
C_SKY_NS_PER_M = 4000.0   # the built-in skyhook's default gain, both axles

SKYHOOK_STUDY = """
name = "python-vs-skyhook"
scenario = "paper"
controllers = ["skyhook", "passive"]
faults = ["on", "off"]
draws = 3
seed = 11
[set]
"simulation.duration_s" = 1.0
"simulation.control_period_s" = 0.001
"faults.heave[0].start_s" = 0.2
"faults.heave[0].end_s" = 0.8
"faults.pitch[0].start_s" = 0.2
"faults.pitch[0].end_s" = 0.8
"metrics.windows[0].name" = "0-1s"
"metrics.windows[0].end_s" = 1.0
"metrics.windows[1].name" = "0.2-0.8s"
"metrics.windows[1].start_s" = 0.2
"metrics.windows[1].end_s" = 0.8
[[vary]]
key = "plant.truth.sprung_mass_kg"
apply = "add"
uniform = { min = -100.0, max = 200.0 }
"""


def skyhook(t, y):
    return [-C_SKY_NS_PER_M * (y[1] - C_M * y[3]), -C_SKY_NS_PER_M * (y[1] + D_M * y[3])]


def test_a_python_skyhook_in_a_sweep_equals_the_builtin_in_every_run():
    r = suspsim.sweep(SKYHOOK_STUDY, threads=2, controller=skyhook)
    assert len(r) == 3
    rows = list(csv.DictReader(io.StringIO(r.runs_csv)))
    assert len(rows) == 3 * 6  # (skyhook, passive, python) x (fault on, off) per run
    assert sum(row["controller"] == "python" for row in rows) == 6
    for run in r.runs:
        for fault in ("on", "off"):
            mine = run["cases"][f"python/fault-{fault}"]
            builtin = run["cases"][f"skyhook/fault-{fault}"]
            assert mine["status"] == builtin["status"] == "reached_end", mine["cause"]
            for window, metrics in builtin["metrics"].items():
                for name, value in metrics.items():
                    assert mine["metrics"][window][name] == pytest.approx(value, rel=1e-12,
                                                                          abs=1e-300), name
    # the drawn masses differ, so the runs are not copies of one another
    masses = {run["values"]["plant.truth.sprung_mass_kg"] for run in r.runs}
    assert len(masses) == 3


class InstanceCounter:
    """A skyhook that records which instance served which simulation: a law shared by two
    simulations would see its step count go back in time."""
    instances = []
    stepped = []  # every instance that stepped, kept alive so that no id is reused

    def __init__(self):
        self.last_t = -1.0
        self.resets = 0
        InstanceCounter.instances.append(self)

    def reset(self):
        self.resets += 1
        self.last_t = -1.0

    def step(self, t, y):
        if t <= self.last_t:
            raise RuntimeError(f"time went back from {self.last_t} to {t}: a shared instance")
        self.last_t = t
        if not any(law is self for law in InstanceCounter.stepped):
            InstanceCounter.stepped.append(self)
        return skyhook(t, y)


@pytest.mark.parametrize("as_class", [True, False])
def test_every_case_of_every_run_gets_its_own_instance(as_class):
    InstanceCounter.instances = []
    InstanceCounter.stepped = []
    prototype = InstanceCounter if as_class else InstanceCounter()
    r = suspsim.sweep(SKYHOOK_STUDY, threads=2, controller=prototype, name="counter")
    # a shared instance would raise "time went back" in its second simulation
    for run in r.runs:
        for fault in ("on", "off"):
            case = run["cases"][f"counter/fault-{fault}"]
            assert case["status"] == "reached_end", case["cause"]
    assert len(InstanceCounter.stepped) == 6  # one instance per case, none stepped twice
    if as_class:
        # one made before the sweep to check the class, then one per case, each reset once
        assert len(InstanceCounter.instances) == 1 + 6
        assert all(law.resets == 1 for law in InstanceCounter.instances)
    else:
        # deep copies (no __init__); the prototype itself never runs
        assert InstanceCounter.instances == [prototype]
        assert prototype.resets == 0 and prototype.last_t == -1.0


def test_a_law_that_raises_fails_its_cases_and_no_other():
    def broken(t, y):
        if t > 0.5:
            raise ValueError("boom")
        return skyhook(t, y)

    r = suspsim.sweep(SKYHOOK_STUDY, threads=2, controller=broken)
    for run in r.runs:
        for fault in ("on", "off"):
            case = run["cases"][f"python/fault-{fault}"]
            assert case["status"] == "controller_error"
            assert "ValueError: boom" in case["cause"]
            assert case["t_end_s"] == pytest.approx(0.5, abs=2e-3)
            assert run["cases"][f"skyhook/fault-{fault}"]["status"] == "reached_end"


def test_bad_controllers_and_names_are_refused_before_any_run():
    with pytest.raises(TypeError, match="controller must be"):
        suspsim.sweep(SKYHOOK_STUDY, controller=42)
    with pytest.raises(ValueError, match="built-in controller"):
        suspsim.sweep(SKYHOOK_STUDY, controller=skyhook, name="skyhook")

    class CannotBeMade:
        def __init__(self):
            raise RuntimeError("no car today")

        def step(self, t, y):
            return [0.0, 0.0]

    with pytest.raises(RuntimeError, match="no car today"):
        suspsim.sweep(SKYHOOK_STUDY, controller=CannotBeMade)


def test_an_interrupt_while_making_a_law_in_a_sweep_thread_is_raised():
    class InterruptedOnTheThirdReset:
        resets = 0

        def reset(self):
            InterruptedOnTheThirdReset.resets += 1
            if InterruptedOnTheThirdReset.resets == 3:  # the second case, in the sweep
                raise KeyboardInterrupt

        def step(self, t, y):
            return [0.0, 0.0]

    with pytest.raises(KeyboardInterrupt):
        suspsim.sweep(SKYHOOK_STUDY, threads=2, controller=InterruptedOnTheThirdReset)


def test_a_name_that_would_break_the_csv_is_refused():
    with pytest.raises(ValueError, match="allowed: letters, digits"):
        suspsim.sweep(SKYHOOK_STUDY, controller=skyhook, name="a,b")


def test_keyboard_interrupt_in_a_swept_law_interrupts_the_script():
    def interrupted(t, y):
        if t > 0.1:
            raise KeyboardInterrupt
        return [0.0, 0.0]

    with pytest.raises(KeyboardInterrupt):
        suspsim.sweep(SKYHOOK_STUDY, threads=2, controller=interrupted)
