"""Property: the discrete barrier keeps h >= 0 at every simulated step, whatever the environment."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from chatmpc_cli.environment import parse_environment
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
    env, gamma = case
    episode = run_episode(env, gamma)
    g = env.gamma_vector(episode.gamma)
    h = np.stack([o.h(episode.states[:, :2]) for o in env.obstacles], axis=1)
    assert np.all(h >= -1e-7), h.min()
    safe_steps = episode.violation <= VIOLATION_TOLERANCE
    # where no slack was needed the discrete barrier condition holds row by row
    rhs = (1 - g) * h[:-1]
    assert np.all((h[1:] >= rhs - VIOLATION_TOLERANCE)[safe_steps])
    assert np.all(np.abs(episode.inputs) <= env.controller.u_max + 1e-7)
