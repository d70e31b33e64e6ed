"""Shared fixtures: the CLI binary and the source folder (set by ctest, tests/python/CMakeLists.txt)."""
import os
import pathlib
import subprocess

import pytest


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    """Under ctest (SUSPSIM_FAIL_ON_SKIP=1) a skipped test is a failure: every dependency is
    installed by scripts/setup.sh, so a skip there means a test that silently checked nothing."""
    outcome = yield
    report = outcome.get_result()
    if report.skipped and os.environ.get("SUSPSIM_FAIL_ON_SKIP") == "1":
        report.outcome = "failed"
        report.longrepr = f"skipped under ctest, which must not happen: {report.longrepr}"

SOURCE_DIR = pathlib.Path(os.environ.get("SUSPSIM_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("SUSPSIM_CLI")
    if not path or not os.path.exists(path):
        pytest.skip("SUSPSIM_CLI is not set (run through ctest)")
    return path


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


def run_cli(cli, *args):
    """Runs the CLI; returns (exit code, stdout, stderr)."""
    p = subprocess.run([cli, *map(str, args)], capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout, p.stderr
