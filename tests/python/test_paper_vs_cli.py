"""The Python results of the paper scenario equal the CLI's.

Tolerances: the metrics (summary.json, printed by nlohmann::json with round-trip precision)
must be equal to 1e-12 relative (the same library code runs on the same inputs, so they are
expected bit for bit). The trajectory CSV prints 10 significant digits, so each array must
match its CSV column to 1e-9 relative per value (+1e-12 times the column's peak).
"""
import csv
import json
import math

import numpy as np
import pytest

import suspsim
from conftest import run_cli

METRIC_RTOL = 1e-12
CSV_RTOL = 1e-9


def _read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], np.array(rows[1:], dtype=float)
    return header, {name: body[:, i] for i, name in enumerate(header)}


def _close(a, b):
    return a == b or math.isclose(a, b, rel_tol=METRIC_RTOL, abs_tol=1e-300)


def _compare_metrics(py_windows, cli_windows):
    assert [w["window"] for w in cli_windows] == list(py_windows)
    worst = 0.0
    for w in cli_windows:
        mine = py_windows[w["window"]]
        for key, value in w.items():
            if key == "window":
                continue
            assert _close(mine[key], value), (w["window"], key, mine[key], value)
            if value != 0:
                worst = max(worst, abs(mine[key] - value) / abs(value))
    return worst


@pytest.fixture(scope="module")
def runs(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("paper")
    code, _, err = run_cli(cli, "run", "--controller", "back-ppf", "--fault", "on", "--quiet",
                           "--out", out / "cli")
    assert code == 0, err
    r = suspsim.simulate(suspsim.scenario("paper"), controller="back-ppf", fault=True,
                         out_dir=out / "py")
    return r, out


def test_metrics_equal_cli(runs):
    r, out = runs
    cli_summary = json.loads((out / "cli" / "summary.json").read_text())
    worst = _compare_metrics(r.metrics, cli_summary["metrics"])
    print(f"worst relative metric difference Python vs CLI: {worst:.3e}")
    assert r.status["reason"] == cli_summary["status"]["reason"]
    assert r.status["steps"] == cli_summary["status"]["steps"]
    assert len(r.envelope_exits) == len(cli_summary["envelope_exits"])


def test_every_csv_column_present_and_equal(runs):
    r, out = runs
    header, columns = _read_csv(out / "cli" / "trajectory.csv")
    assert r.columns == header
    worst = 0.0
    for name in header:
        a, b = r[name], columns[name]
        assert a.shape == b.shape, name
        scale = float(np.max(np.abs(b))) if b.size else 0.0
        assert np.allclose(a, b, rtol=CSV_RTOL, atol=1e-12 * scale + 1e-300), name
        if scale > 0:
            worst = max(worst, float(np.max(np.abs(a - b))) / scale)
    print(f"worst CSV column deviation Python vs CLI (relative to column peak): {worst:.3e}")


def test_files_written_by_python_equal_cli(runs):
    _, out = runs
    assert (out / "py" / "trajectory.csv").read_text() == (out / "cli" / "trajectory.csv").read_text()
    assert (out / "py" / "scenario.toml").read_text() == (out / "cli" / "scenario.toml").read_text()


def _strip_wall(obj):
    if isinstance(obj, dict):
        return {k: _strip_wall(v) for k, v in obj.items() if "wall" not in k}
    if isinstance(obj, list):
        return [_strip_wall(v) for v in obj]
    return obj


def test_paper_summary_equals_cli(cli, tmp_path):
    code, _, err = run_cli(cli, "paper", "--no-figures", "--quiet", "--out", tmp_path / "cli")
    assert code == 0, err
    p = suspsim.paper(out_dir=tmp_path / "py")
    cli_summary = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert _strip_wall(p.summary) == _strip_wall(cli_summary)
    # summary.csv has wall-time columns, so only its shape is compared
    py_csv = (tmp_path / "py" / "summary.csv").read_text().splitlines()
    cli_csv = (tmp_path / "cli" / "summary.csv").read_text().splitlines()
    assert py_csv[0] == cli_csv[0] and len(py_csv) == len(cli_csv)
    assert len(p.cases) == 12
    assert "back-ppf_fault-on" in p.cases


def _report_data(path):
    """The JSON the report draws itself from (the page's data block, its escapes undone)."""
    text = path.read_text()
    start = text.index('id="suspsim-data">') + len('id="suspsim-data">')
    return json.loads(text[start:text.index("</script>", start)])


def test_paper_html_report_has_the_cli_reports_figures(cli, tmp_path):
    code, _, err = run_cli(cli, "paper", "--no-figures", "--quiet", "--html", "--out", tmp_path / "cli")
    assert code == 0, err
    suspsim.paper(out_dir=tmp_path / "py", html=True)
    mine, theirs = _report_data(tmp_path / "py" / "report.html"), _report_data(tmp_path / "cli" / "report.html")
    figures = lambda d: [f for s in d["sections"] if s["kind"] == "figures" for f in s["figures"]]
    assert [f["id"] for f in figures(mine)] == [f["id"] for f in figures(theirs)]
    assert len(figures(mine)) == 24  # figures 3-10 as 11 plots, twice, and figure 11's two
    assert mine["grids"] == theirs["grids"]
    assert [s["y"] for f in figures(mine) for s in f["series"]] == \
        [s["y"] for f in figures(theirs) for s in f["series"]]
    assert mine["title"] == "suspsim paper: paper" and theirs["title"].endswith("(ideal chain)")
    with pytest.raises(ValueError, match="out_dir"):
        suspsim.paper(html=True)
