"""The environments of a study: the named ones, then seeded random ones the robot can pass
(obstacle count, types, positions and margins drawn from ``SeedSequence(seed, (ENV_KEY, k))``),
and the environment file of each, so that a random one can be run with ``chatmpc run --env``."""

from __future__ import annotations

import math
from dataclasses import replace
from typing import TYPE_CHECKING, Sequence

import numpy as np

from .environment import ControllerConfig, Environment, Obstacle
from .study import ENV_KEY, seeds

if TYPE_CHECKING:
    from .study import Episodes

TYPE_POOL = ("vase", "toy", "cat", "glass table", "plant", "chair", "lamp", "dog bed", "bike", "aquarium")


def random_environment(k: int, seed: int, attempts: int = 200) -> Environment:
    """Random environment ``k`` of a study: 1 to 5 obstacles of 1 to 3 types near the
    segment from start to goal (0, 0), start 5 to 9 m away; start and goal at least 0.5 m
    outside every margin, obstacles apart.  Whether the robot gets through is checked
    by :func:`feasible`."""
    rng = seeds(seed, ENV_KEY, k)
    for _ in range(attempts):
        n_types = int(rng.integers(1, 4))
        types = [TYPE_POOL[i] for i in rng.permutation(len(TYPE_POOL))[:n_types]]
        n = int(rng.integers(n_types, 6))
        angle, dist = rng.uniform(0, 2 * math.pi), rng.uniform(5.0, 9.0)
        start = np.array([dist * math.cos(angle), dist * math.sin(angle)])
        normal = np.array([-math.sin(angle), math.cos(angle)])
        obstacles = []
        for j in range(n):
            t = types[j] if j < n_types else types[int(rng.integers(n_types))]
            f, side, margin = rng.uniform(0.2, 0.8), rng.normal(0.0, 0.9), rng.uniform(0.3, 0.8)
            p = (1 - f) * start + side * normal
            obstacles.append(Obstacle(t, (round(float(p[0]), 3), round(float(p[1]), 3)), round(float(margin), 3)))
        if _apart(obstacles, start):
            name = f"random-{k:03d}"
            types_in_order = tuple(dict.fromkeys(o.type for o in obstacles))
            return Environment(
                name=name, start=(round(float(start[0]), 3), round(float(start[1]), 3), 0.0, 0.0), goal=(0.0, 0.0),
                obstacles=tuple(obstacles), controller=ControllerConfig(),
                gamma0={t: 0.4 for t in types_in_order}, update_constant={t: 2.0 for t in types_in_order},
                source=f"<random environment {k} of seed {seed}>",
            )
    raise RuntimeError(f"no random environment {k} found in {attempts} attempts")


def _apart(obstacles: Sequence[Obstacle], start: np.ndarray) -> bool:
    for o in obstacles:
        for point in (start, np.zeros(2)):
            if float(o.clearance(point)) < 0.5:
                return False
    for a in range(len(obstacles)):
        for b in range(a):
            gap = np.linalg.norm(np.subtract(obstacles[a].position, obstacles[b].position))
            if gap < obstacles[a].margin + obstacles[b].margin + 0.1:
                return False
    return True


def feasible(env: Environment, episodes: "Episodes") -> bool:
    """Does the robot reach the goal without softening the barrier at gamma0?"""
    episode = episodes.run(env, env.gamma0)
    return bool(episode.reached_goal) and episode.softened_steps == 0


def study_environments(named: Sequence[Environment], count: int, seed: int, episodes: "Episodes",
                       progress=None) -> list[Environment]:
    """The named environments, then ``count`` random ones that pass :func:`feasible`
    (candidates k = 0, 1, 2, ... in order, so the set depends only on seed and count)."""
    out = list(named)
    k = 0
    while len(out) < len(named) + count:
        env = random_environment(k, seed)
        if feasible(env, episodes):
            out.append(replace(env, name=f"random-{len(out) - len(named):03d}"))
            if progress is not None:
                progress(len(out) - len(named), count)
        k += 1
    return out


def environment_yaml(env: Environment) -> str:
    """An environment file for ``env`` (so a random one can be run with ``chatmpc run --env``)."""
    lines = [f"name: {env.name}", f"start: [{', '.join(f'{v:g}' for v in env.start)}]",
             f"goal: [{env.goal[0]:g}, {env.goal[1]:g}]", "obstacles:"]
    for o in env.obstacles:
        lines.append(f"  - {{type: {o.type}, position: [{o.position[0]:g}, {o.position[1]:g}], margin: {o.margin:g}}}")
    gamma0 = ", ".join(f"{t}: {g:g}" for t, g in env.gamma0.items())
    lines += ["personalization:", f"  gamma0: {{{gamma0}}}", ""]
    return "\n".join(lines)
