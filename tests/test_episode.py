"""Closed-loop behaviour on the paper's environments and trials."""

from __future__ import annotations

import numpy as np
import pytest

from chatmpc_cli.controller import VIOLATION_TOLERANCE
from chatmpc_cli.episode import run_episode
from conftest import PAPER_TRIALS


@pytest.fixture(scope="module")
def paper_runs(paper_env, controllers):
    ctrl = controllers(paper_env)
    return paper_env, [run_episode(paper_env, g, controller=ctrl) for g in PAPER_TRIALS]


def _min_by_type(episode, kind):
    return episode.min_clearance_by_type()[kind]


def test_every_paper_trial_reaches_the_goal_without_barrier_violation(paper_runs):
    env, runs = paper_runs
    for episode in runs:
        assert episode.reached_goal, (env.name, episode.gamma, episode.steps)
        assert episode.softened_steps == 0
        assert np.all(episode.min_clearance > 0)


def test_separating_from_the_vase_increases_the_vase_clearance(paper_runs):
    env, (t1, t2, _) = paper_runs
    assert _min_by_type(t2, "vase") > _min_by_type(t1, "vase") + 0.05


def test_caring_less_about_the_toy_decreases_the_toy_clearance(paper_runs):
    env, (_, t2, t3) = paper_runs
    assert _min_by_type(t3, "toy") < _min_by_type(t2, "toy") - 0.01


def test_discrete_barrier_holds_at_every_step(paper_runs):
    env, runs = paper_runs
    for episode in runs:
        gamma = env.gamma_vector(episode.gamma)
        h = np.stack([o.h(episode.states[:, :2]) for o in env.obstacles], axis=1)
        assert np.all(h >= 0)
        assert np.all(h[1:] >= (1 - gamma) * h[:-1] - VIOLATION_TOLERANCE)


def test_episode_record_has_one_entry_per_step(paper_runs):
    env, runs = paper_runs
    e = runs[0]
    k = e.steps
    assert e.states.shape == (k + 1, 4) and e.inputs.shape == (k, 2)
    assert e.clearance.shape == (k + 1, len(env.obstacles))
    assert len(e.iterations) == len(e.step_seconds) == len(e.violation) == k
    assert np.allclose(e.states[0], env.start)
    assert np.all(np.abs(e.inputs) <= env.controller.u_max + 1e-7)
    d = e.to_dict()
    assert d["steps"] == k and len(d["states"]) == k + 1 and len(d["min_clearance"]) == len(env.obstacles)
