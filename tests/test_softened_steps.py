"""Steps where no plan keeps every barrier rate: the rates give way, the margins do not.

h_j(k+1) >= (1 - gamma_j) h_j(k) with gamma_j near 1 lets the robot close in fast;
a few steps later braking may not keep the rate, and the rows are softened.  A
softened row's margin row (h_j >= 0) stays hard where the subproblem allows it and
costs thirty times a rate's slack otherwise, so the robot keeps out of the margin.
Before margin rows, both episodes below entered a margin at two states.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from chatmpc_cli.environment_file import load_environment
from chatmpc_cli.episode import run_episode
from test_controller_reporting import direct_and_fallback

SOFTENED_ROOM = Path(__file__).parent / "data" / "softened.yaml"
CASES = [
    ("A", {"vase": 0.8, "toy": 0.0738}),       # a study's user, bisected to this θ
    (str(SOFTENED_ROOM), {"aquarium": 0.8, "cat": 0.283, "glass table": 0.447}),
]


@pytest.mark.parametrize("env_name, gamma", CASES)
def test_where_no_rate_can_be_kept_the_robot_stays_out_of_the_margins(env_name, gamma):
    env = load_environment(env_name)
    episode = run_episode(env, gamma)
    assert episode.reached_goal
    assert episode.steps_inside_margin == 0
    assert episode.clearance.min() > -1e-6


def test_the_rates_do_give_way_in_the_cluttered_room():
    """The case exercises softened steps (it is not merely avoided)."""
    episode = run_episode(load_environment(SOFTENED_ROOM), CASES[1][1])
    assert episode.softened_steps >= 3 and episode.steps_inside_margin == 0


def test_the_fallback_path_softens_the_same_way(monkeypatch):
    env = load_environment(SOFTENED_ROOM)
    direct, fallback = direct_and_fallback(env, monkeypatch)
    assert fallback.backend == "cvxpy"
    a = run_episode(env, CASES[1][1], controller=direct)
    b = run_episode(env, CASES[1][1], controller=fallback)
    assert a.steps == b.steps and a.softened_steps == b.softened_steps
    assert np.max(np.abs(a.states - b.states)) < 1e-4
    assert b.steps_inside_margin == 0


def test_a_clearance_a_hair_below_zero_reads_zero_not_minus_zero():
    """A margin row held active leaves the clearance at about -1e-11 m: the summary says 0.000."""
    from rich.console import Console

    from chatmpc_cli.cli.common import summary_table
    from chatmpc_cli.terminal import metres

    env = load_environment(SOFTENED_ROOM)
    episode = run_episode(env, CASES[1][1])
    assert -1e-6 < episode.clearance.min() <= 0
    console = Console(record=True, width=120)
    console.print(summary_table(env, episode))
    text = console.export_text()
    assert "-0.000" not in text and "0.000 m" in text
    assert (metres(-4e-10), metres(-0.0006), metres(0.9148)) == ("0.000", "-0.001", "0.915")
