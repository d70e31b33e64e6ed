"""examples/python/plot_paper.py runs and draws its figure (skipped without matplotlib)."""
import runpy

import pytest

from conftest import SOURCE_DIR

pytest.importorskip("matplotlib")


def test_plot_paper_writes_png(tmp_path):
    module = runpy.run_path(str(SOURCE_DIR / "examples" / "python" / "plot_paper.py"))
    out = tmp_path / "figure.png"
    module["main"](str(out), 2.0)
    assert out.stat().st_size > 10_000
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
