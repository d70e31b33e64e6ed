"""The Python module on its own: scenarios, keys, values, simulate, results."""
import numpy as np
import pytest

import suspsim


def test_builtin_scenario_and_keys():
    s = suspsim.scenario("paper")
    assert s.name == "paper"
    keys = s.keys()
    assert "plant.truth.sprung_mass_kg" in keys
    assert "controller.kind" in keys
    assert list(s) == keys and len(s) == len(keys)
    assert "plant.truth.sprung_mass_kg" in s
    assert "paper" in suspsim.scenario_names()


def test_get_and_set_values():
    s = suspsim.scenario("paper")
    s["plant.truth.sprung_mass_kg"] = 700
    assert s["plant.truth.sprung_mass_kg"] == 700.0
    s.set("controller.kind", "back-ppf")
    assert s.get("controller.kind") == "back-ppf"
    copy = s.copy()
    copy["plant.truth.sprung_mass_kg"] = 800.0
    assert s["plant.truth.sprung_mass_kg"] == 700.0
    assert copy != s


def test_setting_drops_provenance():
    s = suspsim.scenario("paper")
    assert "plant.truth.sprung_mass_kg" in s.provenance
    s["plant.truth.sprung_mass_kg"] = 1300.0
    assert "plant.truth.sprung_mass_kg" not in s.provenance


def test_unknown_key_raises_scenario_error():
    s = suspsim.scenario("paper")
    with pytest.raises(suspsim.ScenarioError, match="plant.truth.no_such_key"):
        s["plant.truth.no_such_key"] = 1.0
    with pytest.raises(ValueError):  # ScenarioError is a ValueError
        s.get("nope")
    with pytest.raises(TypeError):
        s["plant.truth.sprung_mass_kg"] = True


def test_invalid_value_raises_on_simulate_with_the_validate_message():
    s = suspsim.scenario("paper")
    s["plant.truth.sprung_mass_kg"] = -1.0
    with pytest.raises(ValueError, match="sprung_mass_kg"):
        s.validate()
    with pytest.raises(ValueError, match="sprung_mass_kg"):
        suspsim.simulate(s)


def test_dump_round_trips():
    s = suspsim.scenario("paper")
    again = suspsim.load_scenario_string(s.dump(), "dumped.toml")
    assert again == s


def test_simulate_short_run_has_every_column():
    s = suspsim.scenario("paper")
    s["simulation.duration_s"] = 0.5
    s["metrics.windows[0].end_s"] = 0.5
    r = suspsim.simulate(s, controller="back-ppf", fault=False)
    assert r.status["ok"] and r.status["reason"] == "reached_end"
    base = suspsim.trajectory_columns()
    assert r.columns[:len(base)] == base
    assert len(r.columns) > len(base)  # back-ppf signals follow
    for c in r.columns:
        a = r[c]
        assert isinstance(a, np.ndarray) and a.dtype == np.float64 and a.shape == (501,)
    assert r["t_s"][-1] == pytest.approx(0.5)
    assert set(r.to_dict()) == set(r.columns)
    with pytest.raises(KeyError, match="no such column"):
        r["nope"]


def test_fault_true_without_faults_raises():
    s = suspsim.scenario("paper")
    s["simulation.duration_s"] = 0.1
    with pytest.raises(ValueError, match="no fault schedule"):
        suspsim.simulate(suspsim.scenario(str(_bump())), fault=True)


def _bump():
    from conftest import SOURCE_DIR
    return SOURCE_DIR / "scenarios" / "bump.toml"


def test_early_stop_is_a_status_not_an_exception():
    s = suspsim.scenario("paper")
    s["simulation.duration_s"] = 3.0  # the budget is checked every 256 steps
    s["simulation.wall_time_budget_s"] = 1e-9
    r = suspsim.simulate(s, controller="afppf")
    assert not r.status["ok"]
    assert r.status["reason"] == "wall_time_budget"




@pytest.mark.parametrize("model", ["quarter", "full"])
def test_other_vehicle_models_run_with_their_own_columns(model):
    from conftest import SOURCE_DIR
    s = suspsim.load_scenario(SOURCE_DIR / "scenarios" / model / "bump.toml")
    assert s["plant.model"] == model
    r = suspsim.simulate(s)
    assert r.status["ok"], r.status["message"]
    assert r.columns[:2] == ["t_s", "z_s_m"]
    assert len(r["t_s"]) == len(r["z_s_m"]) > 1000
    # the metrics follow the columns: the RMS of z_s'' from the array equals the reported one
    window = r.metrics["0-5s"]
    acc = r["z_s_ddot_m_per_s2"]
    assert window["rms_z_s_ddot_m_per_s2"] == pytest.approx(np.sqrt(np.mean(acc ** 2)), rel=1e-12)
    assert r.summary["model"] == model
    if model == "full":
        assert "phi_rad" in r and "rtf_rr" in r
        assert window["peak_phi_rad"] == 0.0  # both sides on the same track
    else:
        assert "theta_rad" not in r


def test_a_key_of_another_model_is_refused():
    s = suspsim.scenario("paper")
    s["plant.model"] = "quarter"
    with pytest.raises(suspsim.ScenarioError, match="plant.nominal.pitch_inertia_kg_m2"):
        s["plant.nominal.pitch_inertia_kg_m2"] = 600.0
