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
