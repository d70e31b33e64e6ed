"""A controller written in Python: simulate(s, controller=f) with a function or an object."""
import math

import numpy as np
import pytest

import suspsim

STATE_COLUMNS = ["z_s_m", "z_s_dot_m_per_s", "psi_rad", "psi_dot_rad_per_s",
                 "z_uf_m", "z_uf_dot_m_per_s", "z_ur_m", "z_ur_dot_m_per_s"]
C_M, D_M = 1.2, 1.5          # the paper's nominal axle distances
C_SKY_NS_PER_M = 4000.0      # the built-in skyhook's default, both axles


def skyhook(t, y):
    v_front = y[1] - C_M * y[3]
    v_rear = y[1] + D_M * y[3]
    return [-C_SKY_NS_PER_M * v_front, -C_SKY_NS_PER_M * v_rear]


def short_paper(control_period_s=0.001, duration_s=2.0):
    s = suspsim.scenario("paper")
    s["simulation.duration_s"] = duration_s
    s["metrics.windows[0].end_s"] = duration_s
    s["simulation.control_period_s"] = control_period_s
    return s


@pytest.mark.parametrize("control_period_s", [0.001, 0.0])
def test_python_skyhook_matches_the_builtin(control_period_s):
    s = short_paper(control_period_s)
    builtin = suspsim.simulate(s, controller="skyhook")
    mine = suspsim.simulate(s, controller=skyhook)
    assert builtin.status["ok"] and mine.status["ok"], mine.status
    assert len(mine) == len(builtin) == 2001
    for column in STATE_COLUMNS + ["force_front_N", "force_rear_N"]:
        np.testing.assert_allclose(mine[column], builtin[column], rtol=1e-12, atol=0,
                                   err_msg=column)
    assert mine.summary["controller"] == "python"
    assert builtin.summary["controller"] == "skyhook"
    assert mine.metrics["0-15s"]["rms_zs_ddot_m_per_s2"] == pytest.approx(
        builtin.metrics["0-15s"]["rms_zs_ddot_m_per_s2"], rel=1e-12)


class CountingSkyhook:
    def __init__(self):
        self.resets = 0
        self.steps = 0

    def reset(self):
        self.resets += 1
        self.steps = 0

    def step(self, t, y):
        assert isinstance(t, float)
        assert isinstance(y, np.ndarray) and y.dtype == np.float64 and y.shape == (8,)
        self.steps += 1
        return np.array(skyhook(t, y))  # a numpy array works as well as a list


def test_function_and_object_with_step_and_reset():
    s = short_paper(0.001, duration_s=0.2)
    by_function = suspsim.simulate(s, controller=skyhook)
    law = CountingSkyhook()
    by_object = suspsim.simulate(s, controller=law)
    assert law.resets == 1
    assert law.steps == 200  # one per control instant of [0, 0.2) s at 1 kHz
    np.testing.assert_array_equal(by_object["z_s_m"], by_function["z_s_m"])
    suspsim.simulate(s, controller=law)
    assert law.resets == 2 and law.steps == 200


def test_callable_instance_and_lambda():
    class Callable:
        def __call__(self, t, y):
            return (0.0, 0.0)

    s = short_paper(0.001, duration_s=0.1)
    assert suspsim.simulate(s, controller=Callable()).status["ok"]
    assert suspsim.simulate(s, controller=lambda t, y: (0, 0)).status["ok"]


def test_name_choice_still_works_and_bad_choices_raise():
    s = short_paper(0.001, duration_s=0.1)
    assert suspsim.simulate(s, controller="skyhook").summary["controller"] == "skyhook"
    with pytest.raises(ValueError, match="skyhook"):
        suspsim.simulate(s, controller="no-such-law")
    with pytest.raises(TypeError, match="controller must be"):
        suspsim.simulate(s, controller=42)
    with pytest.raises(TypeError, match="pass an instance"):
        suspsim.simulate(s, controller=CountingSkyhook)


def failing_run(law, duration_s=1.0):
    r = suspsim.simulate(short_paper(0.001, duration_s), controller=law)
    assert not r.status["ok"]
    assert r.status["reason"] == "controller_error"
    assert "Python controller" in r.status["message"]
    return r


def test_an_exception_stops_the_run_with_its_type_message_and_time():
    def law(t, y):
        if t >= 0.5:
            raise ValueError("boom")
        return skyhook(t, y)

    r = failing_run(law)
    message = r.status["message"]
    assert "t = 0.5 s" in message and "ValueError: boom" in message, message
    assert "law" in message  # the function's name
    assert r.status["t_s"] == pytest.approx(0.5)
    assert r["t_s"][-1] <= 0.5  # the trajectory up to the failure


def test_a_non_finite_force_stops_the_run():
    r = failing_run(lambda t, y: [math.nan if t >= 0.25 else 0.0, 0.0])
    assert "non-finite force" in r.status["message"]
    assert "t = 0.25 s" in r.status["message"]


@pytest.mark.parametrize("result, expected", [
    ([1.0, 2.0, 3.0], "returned a list of 3 values; expected 2 forces [front, rear] in N"),
    (np.zeros(1), "returned a ndarray of 1 value; expected 2 forces"),
    (None, "returned NoneType (None); expected 2 forces"),
    (5.0, "returned float (5.0); expected 2 forces"),
    ("ab", "returned str ('ab'); expected 2 forces"),
    (["a", 0.0], "returned a front force of type str ('a')"),
    ((0.0, True), "returned a rear force of type bool (True)"),
])
def test_a_result_of_the_wrong_shape_or_type_stops_the_run(result, expected):
    r = failing_run(lambda t, y: result)
    assert expected in r.status["message"], r.status["message"]
    assert r.status["t_s"] == 0.0


def test_an_exception_in_reset_is_raised():
    class Law(CountingSkyhook):
        def reset(self):
            raise RuntimeError("cannot reset")

    with pytest.raises(RuntimeError, match="cannot reset"):
        suspsim.simulate(short_paper(0.001, 0.1), controller=Law())


def test_keyboard_interrupt_in_the_law_interrupts_the_script():
    def law(t, y):
        if t >= 0.05:
            raise KeyboardInterrupt
        return [0.0, 0.0]

    with pytest.raises(KeyboardInterrupt):
        suspsim.simulate(short_paper(0.001, 0.1), controller=law)


def test_the_embedded_scenario_says_which_law_ran_and_still_loads():
    s = short_paper()
    r = suspsim.simulate(s, controller=skyhook)
    first = r.scenario_toml.splitlines()[0]
    assert first.startswith("# This run's controller was Python controller '")
    assert "skyhook" in first and '("python")' in first
    again = suspsim.load_scenario_string(r.scenario_toml)
    assert again["controller.kind"] == suspsim.scenario("paper")["controller.kind"]
    builtin = suspsim.simulate(s, controller="skyhook")
    assert "This run's controller was" not in builtin.scenario_toml
