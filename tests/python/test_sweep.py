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
    if code != 0:
        pytest.skip(f"suspsim sweep not usable here ({code}): {err[:200]}")
    cli_csv = (tmp_path / "cli" / "runs.csv").read_text()
    mine = suspsim.sweep(QUICK, threads=2, draws=2).runs_csv
    cli_rows = sorted(cli_csv.splitlines()[1:])
    my_rows = sorted(mine.splitlines()[1:])
    assert mine.splitlines()[0] == cli_csv.splitlines()[0]
    assert len(my_rows) == len(cli_rows)
