"""The control loop: plant P and controller C_theta, once per time step, start to goal."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Callable, Mapping

import numpy as np

from .blas import one_blas_thread
from .controller import VIOLATION_TOLERANCE, Controller, check_gamma
from .environment import ConfigError, Environment
from .plant import Plant

INSIDE_MARGIN = -1e-6     # a clearance below this (metres) is inside the margin, h < 0


@dataclass(frozen=True)
class Episode:
    """What happened in one run from start to goal (or to max_steps)."""

    environment: str
    gamma: dict[str, float]
    obstacle_types: tuple[str, ...]   # one per obstacle, file order
    states: np.ndarray                # x(0..K), (K+1, 4)
    inputs: np.ndarray                # u(0..K-1), (K, 2)
    clearance: np.ndarray             # z: distance minus margin, (K+1, obstacles)
    reached_goal: bool
    violation: np.ndarray             # largest barrier shortfall of the step's plan, units of h, (K,)
    iterations: np.ndarray            # SCP iterations per step, (K,)
    converged: np.ndarray             # did the step's SCP converge (not stopped on the cap), (K,)
    step_seconds: np.ndarray          # controller wall time per step, (K,)
    cost: float                       # closed-loop cost sum_k l(x(k+1), u(k))
    wall_seconds: float = 0.0
    extras: dict = field(default_factory=dict)

    @property
    def steps(self) -> int:
        return len(self.inputs)

    @property
    def min_clearance(self) -> np.ndarray:
        return self.clearance.min(axis=0)

    @property
    def softened_steps(self) -> int:
        """Steps at which no safe input existed and the barrier rows were softened
        (the plan's barrier shortfall above VIOLATION_TOLERANCE)."""
        return int(np.sum(self.violation > VIOLATION_TOLERANCE))

    @property
    def steps_inside_margin(self) -> int:
        """States at which the robot is inside some obstacle's margin (h < 0): a barrier violation.
        A softened step (``softened_steps``) may still keep outside every margin."""
        return int(np.sum(np.min(self.clearance, axis=1, initial=np.inf) < INSIDE_MARGIN))

    @property
    def unconverged_steps(self) -> int:
        """Steps that stopped before the SCP converged: on the iteration cap (or with no solver answer)."""
        return int(np.sum(~self.converged))

    def min_clearance_by_type(self) -> dict[str, float]:
        out: dict[str, float] = {}
        for t, c in zip(self.obstacle_types, self.min_clearance):
            out[t] = min(out.get(t, np.inf), float(c))
        return out

    def to_dict(self) -> dict:
        """The JSON record of ``chatmpc run --json``."""
        return {
            "environment": self.environment,
            "gamma": dict(self.gamma),
            "reached_goal": bool(self.reached_goal),
            "steps": self.steps,
            "states": self.states.tolist(),
            "inputs": self.inputs.tolist(),
            "obstacle_types": list(self.obstacle_types),
            "clearance": self.clearance.tolist(),
            "min_clearance": self.min_clearance.tolist(),
            "softened_steps": self.softened_steps,
            "steps_inside_margin": self.steps_inside_margin,
            "max_violation": float(np.max(self.violation, initial=0.0)),
            "iterations": self.iterations.tolist(),
            "converged": self.converged.tolist(),
            "unconverged_steps": self.unconverged_steps,
            "step_solve_seconds": self.step_seconds.tolist(),
            "median_step_seconds": float(np.median(self.step_seconds)) if self.steps else 0.0,
            "closed_loop_cost": self.cost,
            "wall_seconds": self.wall_seconds,
        }


def episode_from_dict(e: dict, violation) -> Episode:
    """The Episode a ``to_dict`` record describes, with its per-step barrier slack
    (which the record sums up as ``max_violation``) given apart."""
    steps = len(e["inputs"])
    converged = e.get("converged")
    return Episode(
        environment=e["environment"], gamma=dict(e["gamma"]), obstacle_types=tuple(e["obstacle_types"]),
        states=np.array(e["states"], dtype=float).reshape(-1, 4),
        inputs=np.array(e["inputs"], dtype=float).reshape(-1, 2),
        clearance=np.array(e["clearance"], dtype=float).reshape(len(e["states"]), -1),
        reached_goal=bool(e["reached_goal"]), violation=np.array(violation, dtype=float),
        iterations=np.array(e["iterations"], dtype=int),
        converged=np.array(converged if converged is not None else [True] * steps, dtype=bool),
        step_seconds=np.array(e["step_solve_seconds"], dtype=float),
        cost=float(e["closed_loop_cost"] if e["closed_loop_cost"] is not None else float("nan")),
        wall_seconds=float(e.get("wall_seconds") or 0.0),
    )


def gamma_for(env: Environment, gamma: Mapping[str, float] | None) -> dict[str, float]:
    """Complete and check a per-type gamma mapping (defaults from the environment)."""
    out = dict(env.gamma0)
    for name, value in (gamma or {}).items():
        if name not in out:
            raise ConfigError(
                f"gamma: no obstacle of type '{name}' in environment {env.name}; "
                f"types are {', '.join(env.types)}"
            )
        out[name] = float(value)
    check_gamma(np.array([out[t] for t in env.types]), names=env.types)
    return {t: out[t] for t in env.types}


def run_episode(
    env: Environment,
    gamma: Mapping[str, float] | None = None,
    controller: Controller | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> Episode:
    """Simulate from env.start until within goal_tolerance of the goal or max_steps."""
    t_start = time.perf_counter()
    gamma = gamma_for(env, gamma)
    controller = controller or Controller(env)
    controller.reset()
    cfg = env.controller
    plant = Plant(cfg.dt)
    gamma_vec = env.gamma_vector(gamma)
    x_goal = env.x_goal
    Qd, Rd = np.asarray(cfg.Q), np.asarray(cfg.R)

    x = np.array(env.start, dtype=float)
    states, inputs, violation, iterations, converged, seconds = [x], [], [], [], [], []
    cost = 0.0
    reached = bool(np.linalg.norm(x - x_goal) < cfg.goal_tolerance)
    with one_blas_thread():
        while not reached and len(inputs) < cfg.max_steps:
            result = controller.step(x, gamma_vec)
            x = plant.step(x, result.u)
            err = x - x_goal
            cost += float(err @ (Qd * err) + result.u @ (Rd * result.u))
            states.append(x)
            inputs.append(result.u)
            violation.append(result.violation)
            iterations.append(result.iterations)
            converged.append(result.converged)
            seconds.append(result.seconds)
            reached = bool(np.linalg.norm(err) < cfg.goal_tolerance)
            if progress is not None:
                progress(len(inputs), cfg.max_steps)

    states = np.array(states)
    clearance = np.stack([o.clearance(states[:, :2]) for o in env.obstacles], axis=1)
    return Episode(
        environment=env.name,
        gamma=gamma,
        obstacle_types=tuple(o.type for o in env.obstacles),
        states=states,
        inputs=np.array(inputs).reshape(-1, 2),
        clearance=clearance,
        reached_goal=reached,
        violation=np.array(violation, dtype=float),
        iterations=np.array(iterations, dtype=int),
        converged=np.array(converged, dtype=bool),
        step_seconds=np.array(seconds, dtype=float),
        cost=cost,
        wall_seconds=time.perf_counter() - t_start,
    )
