"""Property: the discrete barrier keeps h >= 0 at every simulated step, whatever the environment."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from chatmpc_cli.environment_file import parse_environment
from chatmpc_cli.controller import VIOLATION_TOLERANCE
from chatmpc_cli.episode import run_episode

coordinate = st.floats(-6.0, 6.0, allow_nan=False)


@st.composite
def feasible_environments(draw):
    """Start at rest outside every margin; one to four obstacles of two or three types."""
    start = [draw(st.floats(-8.0, 8.0)), draw(st.floats(-8.0, 8.0))]
    types = draw(st.lists(st.sampled_from(["vase", "toy", "cat"]), min_size=1, max_size=4))
    obstacles = []
    for kind in types:
        position = [draw(coordinate), draw(coordinate)]
        margin = draw(st.floats(0.2, 1.0))
        if np.hypot(position[0] - start[0], position[1] - start[1]) <= margin + 0.05:
            continue
        if np.hypot(*position) <= margin + 0.05:       # goal (0, 0) inside a margin: unreachable
            continue
        obstacles.append({"type": kind, "position": position, "margin": margin})
    assume(obstacles)
    data = {
        "name": "random",
        "start": [start[0], start[1], 0.0, 0.0],
        "goal": [0.0, 0.0],
        "obstacles": obstacles,
        "controller": {"max_steps": 40},
    }
    env = parse_environment(data, source="<hypothesis>")
    gamma = {t: draw(st.floats(0.02, 1.0)) for t in env.types}
    return env, gamma


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(feasible_environments())
def test_h_stays_nonnegative_at_every_step(case):
    """h >= 0 at every step, unless the controller reported that no safe input existed.

    The horizon is finite: with a large gamma the robot may approach so fast that
    it can no longer brake in time once the obstacle comes within the horizon (no
    recursive feasibility).  Such a step must then be reported as a violation,
    never pass silently.
    """
    env, gamma = case
    episode = run_episode(env, gamma)
    g = env.gamma_vector(episode.gamma)
    h = np.stack([o.h(episode.states[:, :2]) for o in env.obstacles], axis=1)
    violated = episode.violation > VIOLATION_TOLERANCE
    reported_before = np.concatenate([[False], np.cumsum(violated) > 0])   # per state x(k)
    assert np.all(h.min(axis=1)[~reported_before] >= -1e-7), h.min()
    # where no slack was needed the discrete barrier condition holds row by row
    rhs = (1 - g) * h[:-1]
    assert np.all((h[1:] >= rhs - VIOLATION_TOLERANCE)[~violated])
    assert np.all(np.abs(episode.inputs) <= env.controller.u_max + 1e-7)


def test_head_on_approach_with_gamma_one_reports_the_violation():
    """Straight at an obstacle with gamma = 1: once it is within the horizon no input keeps the
    barrier's decay, and the controller says so, before the closest approach, instead of passing silently."""
    env = parse_environment(
        {"start": [0, -6, 0, 0], "goal": [0, 0], "obstacles": [{"type": "vase", "position": [0, -2], "margin": 1.0}],
         "controller": {"max_steps": 40}},
        source="<test>",
    )
    episode = run_episode(env, {"vase": 1.0})
    h = env.obstacles[0].h(episode.states[:, :2])
    closest = int(np.argmin(h))
    assert h[closest] < 1e-3                                   # it comes to the margin
    assert episode.violation[:closest].max() > VIOLATION_TOLERANCE
    careful = run_episode(env, {"vase": 0.4})
    assert env.obstacles[0].h(careful.states[:, :2]).min() >= 0 and careful.softened_steps == 0
