"""The parameter updater f_up: the paper's multiplicative rule, the additive one, and the gamma bounds."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, strategies as st

from chatmpc_cli.interpreter import update_theta

D = {"vase": 2.0, "toy": 2.0}


def test_paper_sequence_from_0_4_with_d_2():
    theta0 = {"vase": 0.4, "toy": 0.4}
    theta1, notes1 = update_theta(theta0, {"vase": -1, "toy": 0}, D)       # "Separate from the vase."
    assert theta1 == pytest.approx({"vase": 0.2, "toy": 0.4}) and notes1 == []
    theta2, notes2 = update_theta(theta1, {"vase": 0, "toy": +1}, D)       # "You don't have to be so careful..."
    assert theta2 == pytest.approx({"vase": 0.2, "toy": 0.8}) and notes2 == []
    assert theta0 == {"vase": 0.4, "toy": 0.4}                             # inputs are not modified


def test_additive_mode_adds_d_times_marker():
    theta, notes = update_theta({"vase": 0.4, "toy": 0.4}, {"vase": -1, "toy": +1},
                                {"vase": 0.1, "toy": 0.25}, mode="additive")
    assert theta == pytest.approx({"vase": 0.3, "toy": 0.65}) and notes == []


def test_lower_bound_holds_and_says_so():
    theta, notes = update_theta({"vase": 0.015, "toy": 0.4}, {"vase": -1, "toy": 0}, D, gamma_min=0.01)
    assert theta["vase"] == pytest.approx(0.01)
    assert len(notes) == 1 and "vase" in notes[0] and "lower bound 0.01" in notes[0]
    again, notes = update_theta(theta, {"vase": -1, "toy": 0}, D, gamma_min=0.01)
    assert again["vase"] == pytest.approx(0.01) and "already at its lower bound" in notes[0]


def test_upper_bound_holds_and_says_so():
    theta, notes = update_theta({"vase": 0.4, "toy": 0.8}, {"vase": 0, "toy": +1}, D)
    assert theta == pytest.approx({"vase": 0.4, "toy": 1.0})
    assert "toy" in notes[0] and "upper bound 1" in notes[0]
    again, notes = update_theta(theta, {"vase": 0, "toy": +1}, D)
    assert again["toy"] == 1.0 and "already at its upper bound" in notes[0]


def test_additive_mode_respects_gamma_min_setting():
    theta, notes = update_theta({"vase": 0.4, "toy": 0.4}, {"vase": -1, "toy": 0}, D,
                                mode="additive", gamma_min=0.05)
    assert theta["vase"] == pytest.approx(0.05) and "lower bound 0.05" in notes[0]


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"mode": "exponential"}, "unknown update mode"),
        ({"gamma_min": 0.0}, "gamma_min"),
        ({"gamma_min": 1.5}, "gamma_min"),
    ],
)
def test_bad_settings_are_value_errors(kwargs, message):
    with pytest.raises(ValueError, match=message):
        update_theta({"vase": 0.4}, {"vase": -1}, {"vase": 2.0}, **kwargs)


def test_bad_marker_is_a_value_error():
    with pytest.raises(ValueError, match="lamp"):
        update_theta({"vase": 0.4}, {"lamp": -1}, {"vase": 2.0})
    with pytest.raises(ValueError, match="-1, 0 or \\+1"):
        update_theta({"vase": 0.4}, {"vase": 2}, {"vase": 2.0})


gammas = st.floats(min_value=0.01, max_value=1.0)
markers = st.sampled_from([-1, 0, 1])
constants = st.floats(min_value=1.01, max_value=10.0)


@given(gammas, gammas, markers, markers, constants, st.sampled_from(["multiplicative", "additive"]))
def test_gamma_stays_within_bounds(g1, g2, s1, s2, d, mode):
    theta, _ = update_theta({"a": g1, "b": g2}, {"a": s1, "b": s2}, {"a": d, "b": d}, mode=mode)
    assert all(0.01 <= v <= 1.0 for v in theta.values())
    if s1 == 0:
        assert theta["a"] == g1
    elif s1 < 0:
        assert theta["a"] <= g1
    else:
        assert theta["a"] >= g1


@given(st.floats(min_value=0.05, max_value=0.45), constants.filter(lambda d: d <= 2.0))
def test_multiplicative_steps_undo_each_other_inside_the_bounds(g, d):
    up, _ = update_theta({"a": g}, {"a": +1}, {"a": d})
    back, _ = update_theta(up, {"a": -1}, {"a": d})
    assert math.isclose(back["a"], g, rel_tol=1e-12)
