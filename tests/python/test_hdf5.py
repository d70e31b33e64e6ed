"""The HDF5 trajectories of the CLI read with h5py (docs/trajectory_files.md).

- `suspsim run --format hdf5` gives one float64 dataset per column of the CSV of the same run
  (`--format csv`), named and ordered as its header, with the same numbers to the CSV's ten
  significant digits: each HDF5 value printed with "%.10g" is the CSV's text, and the text read
  back (float(), strtod) is within 5e-10 relative of the stored double. Every dataset carries a
  `units` string attribute and the file names its scenario, controller, fault case and writer.
"""
import csv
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
