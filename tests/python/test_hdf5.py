"""The HDF5 trajectories of the CLI read with h5py (docs/trajectory_files.md).

- `suspsim run --format hdf5` gives one float64 dataset per column of the CSV of the same run
  (`--format csv`), named and ordered as its header, with the same numbers to the CSV's ten
  significant digits: each HDF5 value printed with "%.10g" is the CSV's text, and the text read
  back (float(), strtod) is within 5e-10 relative of the stored double. Every dataset carries a
  `units` string attribute and the file names its scenario, controller, fault case and writer.
- `suspsim sweep --keep-trajectories` writes a group per run and case (runs x cases of them, as
  runs.csv has rows), and a case's datasets are exactly those of a separate `suspsim run` of that
  case with the run's values set.
"""
import csv
import math
import tomllib

import h5py
import numpy as np
import pytest

from conftest import run_cli

SCENARIO = "scenarios/deployment/paper.toml"  # the physics' and the estimate's columns too


def _csv_text(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def _version(cli):
    code, out, _ = run_cli(cli, "--version")
    assert code == 0
    return out.split()[-1]


@pytest.fixture(scope="module")
def run_pair(cli, source_dir, tmp_path_factory):
    """The same run written as CSV and as HDF5."""
    base = tmp_path_factory.mktemp("hdf5_run")
    args = [source_dir / SCENARIO, "--controller", "afppf-ftc", "--fault", "on",
            "--duration", "5", "--quiet"]
    for fmt in ("csv", "hdf5"):
        code, out, err = run_cli(cli, "run", *args, "--format", fmt, "--out", base / fmt)
        assert code == 0, err
    return base / "csv" / "trajectory.csv", base / "hdf5" / "trajectory.h5"


def test_run_writes_only_the_hdf5_file(run_pair):
    _, h5_path = run_pair
    names = sorted(p.name for p in h5_path.parent.iterdir())
    assert names == ["scenario.toml", "summary.json", "trajectory.h5"]


def test_hdf5_columns_are_the_csv_columns_with_its_numbers(run_pair):
    csv_path, h5_path = run_pair
    header, rows = _csv_text(csv_path)
    assert len(rows) == 5001
    with h5py.File(h5_path, "r") as f:
        # the root group lists its members in creation order; h5py 3.7 iterates a File object
        # by name, and its root group f["/"] in that order
        assert list(f["/"]) == header, "datasets are not the CSV's columns in its order"
        assert sorted(f) == sorted(header)
        assert len(header) > 38 + 4 + 8
        for c, name in enumerate(header):
            d = f[name]
            assert d.dtype == np.float64 and d.ndim == 1 and d.shape == (len(rows),), name
            values = d[:]
            for i, row in enumerate(rows):
                text = row[c]
                assert "%.10g" % values[i] == text, f"{name} row {i}: {values[i]!r} vs {text}"
                parsed = float(text)
                assert abs(parsed - values[i]) <= 5e-10 * abs(values[i]), f"{name} row {i}"


def test_every_dataset_has_its_units(run_pair):
    _, h5_path = run_pair
    expected = {"t_s": "s", "z_s_m": "m", "psi_rad": "rad", "z_s_dot_m_per_s": "m/s",
                "psi_dot_rad_per_s": "rad/s", "z_s_ddot_m_per_s2": "m/s^2",
                "psi_ddot_rad_per_s2": "rad/s^2", "Fv_N": "N", "Fpsi_Nm": "N m",
                "rsd_f": "1", "airborne_f": "1", "est_z_s_m": "m", "d_hat1_m_per_s2": "m/s^2",
                "mu_hat1": "1"}
    with h5py.File(h5_path, "r") as f:
        for name in f:
            units = f[name].attrs["units"]
            assert isinstance(units, str) and units, name
        for name, units in expected.items():
            assert f[name].attrs["units"] == units, name


def test_the_file_names_its_case_and_writer(cli, source_dir, run_pair):
    _, h5_path = run_pair
    name = tomllib.loads((source_dir / SCENARIO).read_text())["name"]
    with h5py.File(h5_path, "r") as f:
        assert f.attrs["scenario"] == name
        assert f.attrs["controller"] == "afppf-ftc"
        assert f.attrs["fault"] == "on"
        assert f.attrs["suspsim_version"] == _version(cli)


def test_the_pandas_recipes_get_every_column_aligned(run_pair):
    """docs/trajectory_files.md: pd.DataFrame({k: f[k][:] for k in f}), and with f["/"] in the
    CSV's order; pandas itself is not installed here, so the dicts it is given are checked."""
    csv_path, h5_path = run_pair
    header, _ = _csv_text(csv_path)
    with h5py.File(h5_path, "r") as f:
        by_name = {k: f[k][:] for k in f}
        columns = {k: f[k][:] for k in f["/"]}
    assert sorted(by_name) == sorted(header)
    assert list(columns) == header
    assert {len(v) for v in columns.values()} == {5001}
    assert np.all(np.diff(columns["t_s"]) > 0)


@pytest.fixture(scope="module")
def kept_sweep(cli, source_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("hdf5_sweep") / "out"
    code, _, err = run_cli(cli, "sweep", source_dir / "studies" / "quick.toml", "--out", out,
                           "--threads", "2", "--no-figures", "--keep-trajectories", "-q")
    assert code == 0, err
    return out


def test_sweep_has_a_group_per_run_and_case(kept_sweep, source_dir):
    study = tomllib.loads((source_dir / "studies" / "quick.toml").read_text())
    cases = [f"{c}_fault-{fault}" for c in study["controllers"] for fault in study["faults"]]
    with open(kept_sweep / "runs.csv", newline="") as f:
        runs_rows = list(csv.DictReader(f))
    with h5py.File(kept_sweep / "trajectories.h5", "r") as f:
        assert f.attrs["study"] == "quick"
        runs = list(f)
        assert runs == [f"run_{i:06d}" for i in range(8)]
        groups = [(r, c) for r in runs for c in f[r]]
        assert len(groups) == len(runs) * len(cases) == len(runs_rows) == 48
        for r in runs:
            assert list(f[r]) == cases
        for row in runs_rows:
            g = f[f"run_{int(row['run']):06d}/{row['controller']}_fault-{row['fault']}"]
            assert g.attrs["status"] == row["status"]
            assert g.attrs["controller"] == row["controller"]
            assert int(f[f"run_{int(row['run']):06d}"].attrs["draw"]) == int(row["draw"])
            assert len(g["t_s"]) == 2001


def test_a_sweep_case_equals_a_separate_run(cli, kept_sweep, source_dir, tmp_path):
    study = tomllib.loads((source_dir / "studies" / "quick.toml").read_text())
    run_group, case = "run_000005", "back-ppf_fault-on"
    with h5py.File(kept_sweep / "trajectories.h5", "r") as f:
        run_attrs = dict(f[run_group].attrs)
        kept = {k: v[:] for k, v in f[run_group][case].items()}  # a group: in column order
    sets = [f"{k}={v!r}" if isinstance(v, float) else f"{k}={v}"
            for k, v in study["set"].items()]
    for key, value in run_attrs.items():
        if key in ("run", "draw"):
            continue
        sets.append(f"{key}={float(value)!r}")
    assert len(sets) == len(study["set"]) + 4  # amplitude, mass, and two effectiveness keys
    args = ["run", study["scenario"], "--controller", "back-ppf", "--fault", "on",
            "--format", "hdf5", "--out", tmp_path / "alone", "--quiet"]
    for s in sets:
        args += ["--set", s]
    code, _, err = run_cli(cli, *args)
    assert code == 0, err
    with h5py.File(tmp_path / "alone" / "trajectory.h5", "r") as f:
        assert list(f["/"]) == list(kept)
        for name in f:
            assert np.array_equal(f[name][:], kept[name]), name
    assert len(kept["t_s"]) == 2001 and math.isclose(kept["t_s"][-1], 2.0)
