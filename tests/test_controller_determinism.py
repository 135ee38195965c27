"""A controller's episode depends on nothing but the episode: after reset() it is bit for bit a fresh one's.

The study reuses controllers across simulated users, and the same seed must give
the same study however many workers run it.  The solvers kept per row pattern
(updated in place), the working set and the multipliers carried from step to
step are the state that could leak from one episode into the next.
"""

from __future__ import annotations

import numpy as np
import pytest

from chatmpc_cli.controller import Controller
from chatmpc_cli.environment_file import load_environment, parse_environment
from chatmpc_cli.episode import run_episode


def _clutter():
    """Ten obstacles between start and goal at N = 16, as in benchmarks/scale.py: squeezes, late rows,
    many row patterns."""
    rng = np.random.default_rng([10, 16, 1])
    obstacles = []
    while len(obstacles) < 10:
        p = rng.uniform(-6.5, 0.5, 2)
        if min(np.linalg.norm(p + 6.0), np.linalg.norm(p)) > 0.8:
            obstacles.append({"type": "box", "position": [float(p[0]), float(p[1])], "margin": 0.3})
    return parse_environment({"name": "clutter", "start": [-6.0, -6.0, 0.0, 0.0], "goal": [0.0, 0.0],
                              "obstacles": obstacles, "controller": {"horizon": 16, "max_steps": 80},
                              "personalization": {"gamma0": 0.3}}, source="<test>")


def _same(a, b) -> bool:
    return (a.steps == b.steps and np.array_equal(a.states, b.states) and np.array_equal(a.inputs, b.inputs)
            and np.array_equal(a.iterations, b.iterations) and np.array_equal(a.violation, b.violation))


@pytest.mark.parametrize("env_name", ["B", "clutter"])
def test_an_episode_after_others_is_a_fresh_controllers(env_name):
    env = _clutter() if env_name == "clutter" else load_environment("B")
    types = env.types
    target = {t: 0.2 for t in types}
    fresh = run_episode(env, target, controller=Controller(env))
    used = Controller(env)
    for value in (0.5, 0.9, 0.1, 0.3):                     # other episodes first, other rows and patterns
        run_episode(env, {t: value for t in types}, controller=used)
    # and a step from a state of no episode, with a warm start of its own, left unfinished
    used.step(np.array(env.start, float) + [0.3, -0.2, 0.4, 0.1], env.gamma_vector(target), np.ones((used.N, 2)))
    again = run_episode(env, target, controller=used)       # run_episode calls reset()
    assert fresh.steps > 10 and fresh.iterations.max() > 1  # the episode exercises the SCP
    assert _same(fresh, again)
    assert _same(fresh, run_episode(env, target, controller=used))
