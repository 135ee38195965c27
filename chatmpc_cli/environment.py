"""Environments: where the robot starts, where it goes, and what it must avoid.

An :class:`Environment` is frozen data: the start state, the goal, the
obstacles (each with its type, position, margin and barrier function h), the
controller's settings and the personalization's start values.  Reading one from
a YAML file (``environments/A.yaml``) and validating it field by field is
``environment_file.py``'s; its errors are :class:`ConfigError`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping

import numpy as np

from .fields import ConfigError  # noqa: F401  (the error of a wrong environment; raised where they are read)


@dataclass(frozen=True)
class Obstacle:
    type: str
    position: tuple[float, float]
    margin: float
    aliases: tuple[str, ...] = ()    # the user's other words for this type ("kitty" for cat)

    def clearance(self, positions: np.ndarray) -> np.ndarray:
        """Distance from each position (..., 2) to the margin circle (negative inside)."""
        return np.linalg.norm(np.asarray(positions) - self.position, axis=-1) - self.margin

    def h(self, positions: np.ndarray) -> np.ndarray:
        """The barrier function h_j = ||p - p_j||^2 - R_j^2."""
        d = np.asarray(positions) - self.position
        return np.sum(d * d, axis=-1) - self.margin**2


@dataclass(frozen=True)
class ControllerConfig:
    dt: float = 0.2
    horizon: int = 8
    Q: tuple[float, ...] = (1.0, 1.0, 1.0, 1.0)
    R: tuple[float, ...] = (1.0, 1.0)
    P: tuple[float, ...] = (100.0, 100.0, 100.0, 100.0)
    u_max: float = 1.0
    max_steps: int = 50
    goal_tolerance: float = 0.5


@dataclass(frozen=True)
class Environment:
    name: str
    start: tuple[float, float, float, float]
    goal: tuple[float, float]
    obstacles: tuple[Obstacle, ...]
    controller: ControllerConfig = field(default_factory=ControllerConfig)
    gamma0: Mapping[str, float] = field(default_factory=dict)
    update_constant: Mapping[str, float] = field(default_factory=dict)
    source: str = "<memory>"

    @property
    def types(self) -> tuple[str, ...]:
        """Obstacle types in order of first appearance: the layout of theta."""
        return tuple(dict.fromkeys(o.type for o in self.obstacles))

    @property
    def aliases(self) -> dict[str, tuple[str, ...]]:
        """Other words for each type, from all its obstacles (types without any left out)."""
        out: dict[str, tuple[str, ...]] = {}
        for o in self.obstacles:
            if o.aliases:
                out[o.type] = tuple(dict.fromkeys(out.get(o.type, ()) + o.aliases))
        return out

    @property
    def x_goal(self) -> np.ndarray:
        return np.array([self.goal[0], self.goal[1], 0.0, 0.0])

    def gamma_vector(self, gamma: Mapping[str, float]) -> np.ndarray:
        """Per-obstacle barrier rate gamma_{m(j)} from a per-type mapping."""
        return np.array([float(gamma[o.type]) for o in self.obstacles])
