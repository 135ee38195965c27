"""Outcome feedback: did the last prompt move the clearance the way it asked?  Cases with known answers."""

from __future__ import annotations

import json

import pytest
from rich.console import Console

from chatmpc_cli.chat import Chat
from chatmpc_cli.environment_file import load_environment
from chatmpc_cli.episode import run_episode
from chatmpc_cli.interpreter import Intent, check_prompt, get_updater
from chatmpc_cli.outcome import LABELS, explain, judge
from chatmpc_cli.session import Session
from chatmpc_cli.theta import GAMMA_MAX, GAMMA_MIN
from conftest import ROOT, chatmpc

D = {"vase": 2.0, "toy": 2.0}


@pytest.fixture(scope="module")
def clearance(controllers):
    """Minimum clearance by type of an episode at theta, in A or B."""
    def get(name, **gamma):
        env = load_environment(name)
        return run_episode(env, gamma, controller=controllers(env)).min_clearance_by_type()
    return get


def case(clearance, name, before, after, marker):
    return judge(marker, before, after, clearance(name, **before), clearance(name, **after))


def test_separate_from_the_vase_moves_it_away_as_asked(clearance):
    out = case(clearance, "A", {"vase": 0.4, "toy": 0.4}, {"vase": 0.2, "toy": 0.4}, {"vase": -1, "toy": 0})
    assert list(out) == ["vase"]                           # only the type asked about
    o = out["vase"]
    assert o.label == "as asked" and o.clearance_before == pytest.approx(0.915, abs=2e-3)
    assert o.clearance_after == pytest.approx(1.265, abs=2e-3)
    assert explain(out) == ["vase: clearance 0.915 → 1.265 m, further away as asked."]


def test_a_step_on_the_flat_part_of_the_staircase_is_no_change(clearance):
    """gamma_toy 0.57 -> 0.8 (gamma_vase 0.2): the toy is passed at 0.506 m either way."""
    out = case(clearance, "A", {"vase": 0.2, "toy": 0.57}, {"vase": 0.2, "toy": 0.8}, {"vase": 0, "toy": +1})
    assert out["toy"].label == "no change"
    (line,) = explain(out, get_updater("adaptive"), {}, D)
    assert "no change" in line and "γ 0.57 → 0.8 made no difference" in line
    assert "Asking again moves γ 0.8 → 1 (its bound)" in line


@pytest.mark.parametrize("gamma, marker", [(GAMMA_MAX, +1), (GAMMA_MIN, -1)])
def test_a_gamma_at_its_bound_cannot_go_further(clearance, gamma, marker):
    theta = {"vase": 0.4, "toy": gamma}
    after, _, notes = get_updater("paper").update(theta, {"vase": 0, "toy": marker}, D)
    assert after == theta and "so it stays" in notes[0]
    out = case(clearance, "A", theta, after, {"vase": 0, "toy": marker})
    assert out["toy"].label == "at bound"
    (line,) = explain(out)
    assert "cannot go further" in line and "margin in the environment file" in line


def test_keeping_away_from_both_can_bring_the_robot_closer_to_one(clearance):
    """In B, "keep clear of both" from (0.4, 0.4) to (0.2, 0.2): the route changes and the toy is
    passed closer (0.821 -> 0.639 m), the opposite of what was asked."""
    out = case(clearance, "B", {"vase": 0.4, "toy": 0.4}, {"vase": 0.2, "toy": 0.2}, {"vase": -1, "toy": -1})
    assert {t: o.label for t, o in out.items()} == {"vase": "as asked", "toy": "opposite"}
    lines = explain(out, get_updater("adaptive"), {}, D)
    assert "the opposite of what was asked" in lines[1] and "/undo puts γ back to 0.4" in lines[1]
    assert "Asking again moves γ 0.2 → 0.1" in lines[1]


def test_labels_are_the_four_documented():
    assert LABELS == ("as asked", "opposite", "no change", "at bound")


class Keywords:
    """Stand-in f_int: 'away from the X' is -1 for X, 'closer to the X' +1."""

    def __init__(self, types):
        self.types = tuple(types)

    def load(self):
        return self

    def with_types(self, types):
        return Keywords(types)

    def extract(self, prompt):
        text = check_prompt(prompt)
        marker = {t: -1 if f"away from the {t}" in text else +1 if f"closer to the {t}" in text else 0
                  for t in self.types}
        return Intent(text, marker, "keywords")


def test_the_chat_says_what_the_prompt_did_even_without_a_trial():
    env = load_environment("A")
    console = Console(record=True, width=200)
    session = Session(env, interpreter=Keywords(env.types), theta={"vase": GAMMA_MIN, "toy": 0.4}, draw=False)
    talk = Chat(session, console)
    talk.trial()
    talk.handle("Keep away from the toy please.")
    talk.handle("Keep away from the vase please.")            # at the lower bound: no new trial
    text = console.export_text()
    assert "toy: clearance" in text and "further away as asked" in text
    assert "vase: γ is at its lower bound 0.01 and cannot go further" in text
    assert len(session.current_trials) == 2


def test_replay_records_the_outcome_of_every_prompt(tmp_path):
    result = chatmpc("replay", ROOT / "prompts" / "paper.txt", "--env", "A", "--json", tmp_path / "r.json",
                     "--out", tmp_path, cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    trials = json.loads((tmp_path / "r.json").read_text())["environments"][0]["trials"]
    assert [t["outcome"] for t in trials] == [None, {"vase": "as asked"}, {"toy": "as asked"}]
    assert "vase: clearance 0.915 → 1.265 m, further away as asked." in result.stdout


def test_feedback_gives_the_updater_the_labels_and_the_types_another_type_moved():
    """Between two trials only the vase's gamma changed (from 0.4): the toy's clearance moved
    with it (drifted), the lamp's moved by less than TOLERANCE; a theta the last trial did not
    run at gets no feedback."""
    from types import SimpleNamespace

    from chatmpc_cli.interpreter import Feedback
    from chatmpc_cli.outcome import TOLERANCE, feedback

    def trial(gamma, clearance, outcome=None):
        episode = SimpleNamespace(min_clearance_by_type=lambda: dict(clearance))
        return SimpleNamespace(gamma=dict(gamma), episode=episode, outcome=outcome or {})

    before = trial({"vase": 0.4, "toy": 0.4, "lamp": 0.4}, {"vase": 0.3, "toy": 0.9, "lamp": 0.5})
    vase = judge({"vase": -1}, {"vase": 0.4}, {"vase": 0.2}, {"vase": 0.3}, {"vase": 0.6})
    after = trial({"vase": 0.2, "toy": 0.4, "lamp": 0.4}, {"vase": 0.6, "toy": 0.7, "lamp": 0.5 + TOLERANCE / 2},
                  vase)
    assert feedback([before, after], after.gamma) == Feedback({"vase": "as asked"}, frozenset({"toy"}), {"vase": 0.4})
    assert feedback([after], after.gamma) == Feedback({"vase": "as asked"}, frozenset(), {})
    assert feedback([before, after], {**after.gamma, "toy": 0.8}) == Feedback()
