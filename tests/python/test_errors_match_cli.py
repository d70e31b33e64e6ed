"""Errors raise with exactly the message the CLI prints (`suspsim run: <message>` on stderr)."""
import pytest

import suspsim
from conftest import SOURCE_DIR, run_cli

BAD = sorted((SOURCE_DIR / "tests" / "scenarios_bad").glob("*.toml"))


@pytest.mark.parametrize("path", BAD, ids=[p.stem for p in BAD])
def test_bad_scenario_file_message_equals_cli(cli, path):
    code, _, err = run_cli(cli, "run", path)
    assert code == 2
    prefix = "suspsim run: "
    first = err.splitlines()[0]
    assert first.startswith(prefix)
    with pytest.raises(ValueError) as info:
        s = suspsim.scenario(str(path))
        suspsim.simulate(s)
    assert str(info.value) == first[len(prefix):]


def test_unknown_controller_message_equals_cli(cli):
    code, _, err = run_cli(cli, "run", "--controller", "nope", "--duration", "0.01")
    assert code == 2
    with pytest.raises(ValueError) as info:
        suspsim.simulate("paper", controller="nope")
    assert str(info.value) == err.splitlines()[0][len("suspsim run: "):]


def test_missing_file_message_equals_cli(cli, tmp_path):
    missing = tmp_path / "missing.toml"
    code, _, err = run_cli(cli, "run", missing)
    assert code == 2
    with pytest.raises(ValueError) as info:
        suspsim.scenario(str(missing))
    assert str(info.value) == err.splitlines()[0][len("suspsim run: "):]
