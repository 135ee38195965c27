"""The parameter updater f_up: the paper's multiplicative rule, the additive one, and the gamma bounds."""

from __future__ import annotations

import math

import pytest
from hypothesis import example, given, strategies as st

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


# ------------------------------------------------------------------ the updaters by name

from chatmpc_cli.interpreter import AdaptiveStep, Feedback, get_updater  # noqa: E402
from chatmpc_cli.interpreter.updater import UPDATER_NAMES, state_from_dict, state_to_dict  # noqa: E402
from chatmpc_cli.theta import BOUNDS_TEXT, GAMMA_MAX, GAMMA_MIN  # noqa: E402

D2 = {"t": 2.0, "u": 2.0}
SIDE_ = st.none() | st.floats(min_value=0.001, max_value=1.0)
PAPER_MARKERS = [{"vase": -1, "toy": 0}, {"vase": 0, "toy": +1}]     # prompts/paper.txt, as read


def run(updater, markers, theta, d=D, state=None):
    """theta after each marker, carrying the updater's state."""
    path = [dict(theta)]
    for marker in markers:
        theta, state, _ = get_updater(updater).update(theta, marker, d, state)
        path.append(theta)
    return path, state


@pytest.mark.parametrize("name", UPDATER_NAMES)
def test_every_updater_has_a_name_and_multiplicative_is_the_papers(name):
    assert get_updater(name).name == name
    assert get_updater("multiplicative").name == "paper" and get_updater(" Adaptive ").name == "adaptive"
    with pytest.raises(ValueError, match="expected paper, additive, adaptive"):
        get_updater("exponential")


@pytest.mark.parametrize("name", ["paper", "adaptive"])
def test_paper_prompts_give_the_papers_theta_sequence(name):
    path, _ = run(name, PAPER_MARKERS, {"vase": 0.4, "toy": 0.4})
    assert path == [pytest.approx(t) for t in ({"vase": 0.4, "toy": 0.4}, {"vase": 0.2, "toy": 0.4},
                                                {"vase": 0.2, "toy": 0.8})]


def test_adaptive_bisects_in_log_gamma_inside_its_bracket():
    markers = [{"toy": -1}, {"toy": +1}, {"toy": -1}, {"toy": +1}]
    path, state = run("adaptive", markers, {"toy": 0.4}, {"toy": 2.0})
    assert [p["toy"] for p in path] == pytest.approx([0.4, 0.2, 0.2 * 2**0.5, 0.2 * 2**0.25, 0.2 * 2**0.375])
    assert (state["toy"].low, state["toy"].high) == pytest.approx((0.2 * 2**0.25, 0.2 * 2**0.5))
    assert state["toy"].last == +1 and state["toy"].exponent == pytest.approx(0.125)
    paper, _ = run("paper", markers, {"toy": 0.4}, {"toy": 2.0})
    assert [p["toy"] for p in paper] == pytest.approx([0.4, 0.2, 0.4, 0.2, 0.4])     # for ever


def halving_on_reversal(gamma, markers, d=2.0):
    """The adaptive rule before brackets: the exponent halves when the marker reverses, and
    doubles back (up to 1) after more than two prompts the same way."""
    path, last, e, run_ = [gamma], 0, 1.0, 0
    for s in markers:
        if last == -s:
            e, run_ = e / 2, 1
        else:
            run_ += 1
            e = min(1.0, 2 * e) if last == s and run_ > 2 else e
        last, gamma = s, gamma * d ** (s * e)
        path.append(gamma)
    return path


def test_adaptive_reaches_a_band_between_grid_points_in_fewer_prompts_than_halving_did():
    """Clearance -log(gamma), a band that needs gamma in [0.21, 0.225] (between the paper's
    0.2 and 0.4): the bracket bisects after every answer, the old rule only on reversals."""
    def prompts(step):
        theta, markers = {"t": 0.4}, []
        for k in range(12):
            if 0.21 <= theta["t"] <= 0.225:
                return k, markers
            markers.append(-1 if theta["t"] > 0.225 else +1)
            theta = step(theta, markers)
        return None, markers

    state = {}

    def bracket(theta, markers):
        new, state["s"], _ = get_updater("adaptive").update(theta, {"t": markers[-1]}, {"t": 2.0}, state.get("s"))
        return new

    new_k, _ = prompts(bracket)
    old_k, _ = prompts(lambda theta, markers: {"t": halving_on_reversal(0.4, markers)[-1]})
    assert (new_k, old_k) == (4, 5)


def test_adaptive_drops_a_bracket_side_a_marker_contradicts_or_a_collapsed_bracket():
    adaptive = get_updater("adaptive")
    # "further" at 0.2 although "closer" was asked at 0.3: that side is stale; the paper's step
    theta, state, _ = adaptive.update({"t": 0.2}, {"t": -1}, {"t": 2.0}, {"t": AdaptiveStep(+1, 0.5, 1, 0.3, 0.4)})
    assert theta["t"] == pytest.approx(0.1) and (state["t"].low, state["t"].high) == (None, 0.2)
    # still "closer" inside a bracket narrower than d**(1/8): the far side is given up
    theta, state, _ = adaptive.update({"t": 0.305}, {"t": +1}, {"t": 2.0},
                                      {"t": AdaptiveStep(+1, 0.1, 3, 0.3, 0.31)})
    assert theta["t"] == pytest.approx(0.61) and (state["t"].low, state["t"].high) == (0.305, None)


def test_adaptive_no_change_asked_again_drops_the_brackets_far_side():
    """Bisecting [0.2, 0.4] went to 0.283 and the clearance did not move: "closer" again
    means the flat step reaches past 0.4 as well (a side set on another route), so the
    paper's step follows; without that outcome the bisection goes on to 0.336."""
    adaptive, state = get_updater("adaptive"), {"t": AdaptiveStep(+1, 0.5, 1, 0.2, 0.4)}
    theta, new, _ = adaptive.update({"t": 0.283}, {"t": +1}, {"t": 2.0}, state, feedback=Feedback({"t": "no change"}))
    assert theta["t"] == pytest.approx(0.566) and (new["t"].low, new["t"].high) == (0.283, None)
    theta, new, _ = adaptive.update({"t": 0.283}, {"t": +1}, {"t": 2.0}, state)
    assert theta["t"] == pytest.approx(math.sqrt(0.283 * 0.4)) and (new["t"].low, new["t"].high) == (0.283, 0.4)
    # asked the other way after no change: the bracket holds, a bisection as before
    theta, _, _ = adaptive.update({"t": 0.283}, {"t": -1}, {"t": 2.0}, state, feedback=Feedback({"t": "no change"}))
    assert theta["t"] == pytest.approx(math.sqrt(0.2 * 0.283))


def test_adaptive_drops_the_bracket_of_a_type_whose_clearance_another_type_moved():
    state = {"t": AdaptiveStep(-1, 0.5, 1, 0.1, 0.2), "u": AdaptiveStep(-1, 1.0, 1, None, 0.4)}
    theta, new, _ = get_updater("adaptive").update({"t": 0.141, "u": 0.2}, {"t": -1, "u": 0}, D2, state,
                                                   feedback=Feedback({}, frozenset({"t"})))
    assert theta == pytest.approx({"t": 0.0705, "u": 0.2}) and (new["t"].low, new["t"].high) == (None, 0.141)
    theta, _, _ = get_updater("adaptive").update({"t": 0.141, "u": 0.2}, {"t": -1, "u": 0}, D2, state)
    assert theta["t"] == pytest.approx(math.sqrt(0.1 * 0.141))


@pytest.mark.parametrize("label", ["no change", "at bound"])
def test_adaptive_moves_only_the_types_asked_about_whatever_the_last_trial_showed(label):
    """The toy's clearance did not move and "closer to the toy" is asked again: the bike and
    the vase, not asked about, keep their gamma."""
    theta0 = {"toy": 0.8, "bike": 0.05, "vase": 0.4}
    state = {"toy": AdaptiveStep(+1, 1.0, 1, 0.4, None), "bike": AdaptiveStep(-1, 1.0, 3, None, 0.1)}
    d = {t: 2.0 for t in theta0}
    theta, new, _ = get_updater("adaptive").update(theta0, {"toy": +1}, d, state, feedback=Feedback({"toy": label}))
    assert theta == pytest.approx({"toy": 1.0, "bike": 0.05, "vase": 0.4}) and new["bike"] == state["bike"]


@given(st.floats(min_value=0.001, max_value=1.0), st.sampled_from([-1, 1]), st.floats(min_value=1.01, max_value=4.0),
       st.integers(-1, 1), st.floats(min_value=1 / 64, max_value=1.0), SIDE_, SIDE_,
       st.sampled_from([None, "as asked", "opposite", "no change", "at bound"]), st.booleans(),
       st.floats(min_value=0.001, max_value=1.0), st.integers(-1, 1))
def test_adaptive_with_feedback_never_moves_gamma_against_its_marker(gamma, s, d, last, exponent, low, high, label,
                                                                    drifted, other, other_last):
    state = {"t": AdaptiveStep(last, exponent, 1, low, high), "u": AdaptiveStep(other_last, exponent, 1)}
    fb = Feedback({"t": label} if label else {}, frozenset({"t"}) if drifted else frozenset())
    theta, _, _ = get_updater("adaptive").update({"t": gamma, "u": other}, {"t": s}, {"t": d, "u": d}, state,
                                                 feedback=fb)
    assert theta["t"] <= gamma if s < 0 else theta["t"] >= gamma
    if GAMMA_MIN <= gamma:
        assert GAMMA_MIN <= theta["t"] <= GAMMA_MAX
    assert theta["u"] == other        # a type the marker leaves at 0 never moves


def test_adaptive_keeps_one_state_per_type():
    path, state = run("adaptive", [{"vase": -1, "toy": +1}, {"vase": +1, "toy": +1}],
                      {"vase": 0.4, "toy": 0.1})
    assert path[-1] == pytest.approx({"vase": 0.2 * 2**0.5, "toy": 0.4})
    assert state["vase"].exponent == pytest.approx(0.5) and state["toy"].exponent == 1.0
    assert (state["vase"].low, state["vase"].high, state["toy"].low, state["toy"].high) == (0.2, 0.4, 0.2, None)


@given(st.floats(min_value=-4.0, max_value=-0.1), st.floats(min_value=0.09, max_value=0.5))
@example(-0.1, 0.21)      # a band the paper's rule reaches only through the clamp at GAMMA_MAX
def test_adaptive_reaches_any_band_of_a_monotone_response_and_paper_need_not(centre, width):
    """A monotone response c(gamma) = -log(gamma) and a user who says -1 below the band
    and +1 above it: adaptive's bisection gets in; the paper's rule only visits 0.4 * 2**k.
    The band spans a ratio e**width in gamma, above d**(1/8) = e**0.087: a bracket narrower
    than that is given up as stale (updater.COLLAPSED), so narrower bands are not promised."""
    low, high = -centre - width / 2, -centre + width / 2

    def reach(name, budget=40):
        theta, state = {"t": 0.4}, None
        for k in range(budget + 1):
            c = -math.log(theta["t"])
            if low <= c <= high:
                return k
            s = -1 if c < low else +1
            if theta["t"] == (GAMMA_MIN if s < 0 else GAMMA_MAX):
                return None
            theta, state, _ = get_updater(name).update(theta, {"t": s}, {"t": 2.0}, state)
        return None

    steps = reach("adaptive")
    assert steps is not None and steps <= 20
    # the paper's rule visits 0.4 * 2**k, clamped to the bounds (0.4 -> 0.8 -> 1.0)
    grid = {min(max(0.4 * 2.0**k, GAMMA_MIN), GAMMA_MAX) for k in range(-8, 3)}
    on_grid = any(low <= -math.log(g) <= high for g in grid)
    if not on_grid:
        assert reach("paper") is None


SIDE = st.none() | st.floats(min_value=0.001, max_value=1.0)


@given(st.sampled_from(UPDATER_NAMES), st.floats(min_value=0.001, max_value=1.0), st.sampled_from([-1, 1]),
       st.floats(min_value=1.01, max_value=4.0), st.integers(-1, 1), st.floats(min_value=1 / 64, max_value=1.0),
       st.integers(0, 5), SIDE, SIDE)
def test_no_updater_moves_gamma_against_its_marker(name, gamma, s, d, last, exponent, runs, low, high):
    """Wherever gamma starts (even below GAMMA_MIN, as in an old profile) and whatever the
    state, a bracket that contradicts gamma included."""
    state = {"t": AdaptiveStep(last, exponent, runs, low, high)}
    theta, new_state, _ = get_updater(name).update({"t": gamma}, {"t": s}, {"t": d}, state)
    assert theta["t"] <= gamma if s < 0 else theta["t"] >= gamma
    if GAMMA_MIN <= gamma:
        assert GAMMA_MIN <= theta["t"] <= GAMMA_MAX
    assert set(new_state) <= {"t"}


def test_state_round_trips_and_bad_state_is_refused():
    state = {"glass table": AdaptiveStep(-1, 0.25, 2), "vase": AdaptiveStep(1, 0.5, 1, 0.2, 0.4)}
    assert state_from_dict(state_to_dict(state)) == state
    assert state_from_dict({"vase": {"last": -1, "exponent": 1.0, "run": 1}}) == {"vase": AdaptiveStep(-1, 1.0, 1)}
    with pytest.raises(ValueError, match="updater_state.vase.low"):
        state_from_dict({"vase": {"last": 1, "low": -0.2}})
    with pytest.raises(ValueError, match="updater_state.vase.exponent"):
        state_from_dict({"vase": {"last": 1, "exponent": 0, "run": 1}})
    with pytest.raises(ValueError, match="updater_state.vase.last"):
        state_from_dict({"vase": {"last": 2}})


def test_additive_steps_by_its_own_constant_not_the_papers_ratio():
    additive = get_updater("additive")
    assert additive.constants({"vase": 2.0}) == {"vase": 0.1}
    assert additive.constants({"vase": 2.0}, 0.05) == {"vase": 0.05}
    assert get_updater("adaptive").constants({"vase": 1.5}) == {"vase": 1.5}


# ------------------------------------------------------------------ issue: the updater's bounds

@pytest.mark.parametrize("name", UPDATER_NAMES)
def test_keep_away_below_gamma_min_never_raises_gamma(name):
    """gamma_min = 0.5 and gamma = 0.4: "keep away" (-1) leaves 0.4, it is not lifted to 0.5."""
    theta, _, notes = get_updater(name).update({"vase": 0.4}, {"vase": -1}, {"vase": 2.0}, gamma_min=0.5)
    assert theta["vase"] == 0.4
    assert "already below its lower bound 0.5, so it stays" in notes[0]


@pytest.mark.parametrize("name", UPDATER_NAMES)
def test_after_a_gamma_below_gamma_min_minus_one_never_raises_it(name):
    low = GAMMA_MIN / 2                    # as /set vase=0.005 once allowed, or an old profile holds
    theta, _, _ = get_updater(name).update({"vase": low}, {"vase": -1}, {"vase": 2.0})
    assert theta["vase"] == low
    theta, _, _ = get_updater(name).update({"vase": low}, {"vase": +1}, {"vase": 2.0})
    assert theta["vase"] > low


def test_the_real_interpreter_reading_keep_away_never_raises_gamma():
    from chatmpc_cli.interpreter import Interpreter

    result = Interpreter(("vase", "toy")).interpret("Keep away from the vase.", {"vase": 0.4, "toy": 0.4},
                                                    {"vase": 2.0, "toy": 2.0}, gamma_min=0.5)
    assert result.marker["vase"] == -1
    assert result.gamma_after["vase"] == 0.4 and "stays" in result.note


def test_set_profiles_and_gamma_option_use_gamma_min(tmp_path):
    import json

    from chatmpc_cli.chat_commands import HELP
    from chatmpc_cli.environment_file import load_environment
    from chatmpc_cli.changes import SessionError
    from chatmpc_cli.session import Session
    from conftest import chatmpc

    env = load_environment("A")
    session = Session(env, draw=False)
    with pytest.raises(SessionError, match=re_escape(BOUNDS_TEXT)):
        session.set_gamma("vase", GAMMA_MIN / 2)
    assert session.set_gamma("vase", GAMMA_MIN).gamma_after["vase"] == GAMMA_MIN
    assert BOUNDS_TEXT in HELP

    profile = tmp_path / "profile.json"
    profile.write_text(json.dumps({"format": 1, "theta": {"vase": GAMMA_MIN / 2, "toy": 0.4}}))
    resumed = Session(env, profile=profile, draw=False)
    assert resumed.theta["vase"] == GAMMA_MIN
    assert any(f"raised to the lower bound {GAMMA_MIN:g}" in n for n in resumed.notes)

    result = chatmpc("run", "--env", "A", "--gamma", f"vase={GAMMA_MIN / 2}", cwd=tmp_path)
    assert result.returncode == 2 and f"must lie in {BOUNDS_TEXT}" in result.stderr


def re_escape(text: str) -> str:
    import re

    return re.escape(text)


def test_a_type_the_route_moved_remembers_the_type_that_moved_it():
    """The lamp's step from 0.1 to 0.05 moved the chair's clearance (the chair drifted): the
    chair remembers the lamp and where it was, and loses its bracket."""
    state = {"chair": AdaptiveStep(+1, 1.0, 1, 0.2, 0.8)}
    fb = Feedback({"lamp": "as asked"}, frozenset({"chair"}), {"lamp": 0.1})
    _, new, _ = get_updater("adaptive").update({"lamp": 0.05, "chair": 0.4}, {"chair": +1}, {"lamp": 2.0, "chair": 2.0},
                                               state, feedback=fb)
    assert (new["chair"].route, new["chair"].route_gamma) == ("lamp", 0.1)
    assert new["chair"].low == 0.4 and new["chair"].high is None       # the old bracket is gone


@pytest.mark.parametrize("label", ["no change", "at bound"])
def test_when_its_own_gamma_moves_it_no_more_the_type_that_moved_it_goes_halfway_back(label):
    state = {"chair": AdaptiveStep(+1, 1.0, 1, 0.4, None, "lamp", 0.1)}
    theta0 = {"lamp": 0.05, "chair": 1.0 if label == "at bound" else 0.8}
    theta, new, notes = get_updater("adaptive").update(theta0, {"chair": +1}, {"lamp": 2.0, "chair": 2.0}, state,
                                                       feedback=Feedback({"chair": label}))
    assert theta["lamp"] == pytest.approx(math.sqrt(0.05 * 0.1))
    assert theta["chair"] >= theta0["chair"]
    assert any("halfway back to 0.1" in n and "chair's clearance moved with the lamp's gamma" in n for n in notes)
    again, _, _ = get_updater("adaptive").update(theta0, {"chair": +1}, {"lamp": 2.0, "chair": 2.0}, state,
                                                 feedback=Feedback({"chair": "as asked"}))
    assert again["lamp"] == 0.05          # while its own gamma still moves it, nothing else moves
    asked, _, _ = get_updater("adaptive").update(theta0, {"chair": +1, "lamp": -1}, {"lamp": 2.0, "chair": 2.0}, state,
                                                 feedback=Feedback({"chair": label}))
    assert asked["lamp"] < 0.05           # a type the prompt asks about follows its own marker


def test_the_route_survives_the_state_s_json():
    state = {"chair": AdaptiveStep(+1, 0.5, 2, 0.4, None, "lamp", 0.1)}
    assert state_from_dict(state_to_dict(state)) == state
    with pytest.raises(ValueError, match="route"):
        state_from_dict({"chair": {"route": "lamp"}})
