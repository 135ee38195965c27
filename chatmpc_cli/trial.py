"""A trial: one run from start to goal in the personalization loop, and what the profile keeps of it."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from .environment import Environment

if TYPE_CHECKING:  # the control loop (cvxpy) is imported only when a trial runs
    from .episode import Episode


@dataclass(frozen=True)
class Trial:
    """One run from start to goal in the personalization loop."""

    number: int                      # 1, 2, ... within its environment
    environment: str
    gamma: dict[str, float]          # theta restricted to the environment's types
    prompt: str | None
    marker: dict[str, int] | None
    episode: "Episode"
    pictures: dict[str, str] = field(default_factory=dict)
    changed: bool = True             # did theta change since the previous trial here
    note: str = ""
    seconds: dict[str, float] = field(default_factory=dict)   # episode, pictures
    outcome: dict = field(default_factory=dict)   # type -> outcome.Outcome of the prompt before this trial

    def summary(self, env: Environment) -> dict:
        """What the profile keeps of a trial (the episode itself is not stored)."""
        e = self.episode
        return {
            "trial": self.number,
            "environment": self.environment,
            "gamma": dict(self.gamma),
            "steps": e.steps,
            "reached_goal": bool(e.reached_goal),
            "min_clearance": [
                {"type": o.type, "position": list(o.position), "clearance": round(float(c), 6)}
                for o, c in zip(env.obstacles, e.min_clearance)
            ],
            "min_clearance_by_type": {t: round(c, 6) for t, c in e.min_clearance_by_type().items()},
            "softened_steps": e.softened_steps,
            "steps_inside_margin": e.steps_inside_margin,
            "pictures": dict(self.pictures),
        }
