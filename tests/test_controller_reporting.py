"""What the controller reports: steps stopped on the iteration cap, and the fallback to cvxpy."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from rich.console import Console

from chatmpc_cli import subproblem_clarabel
from chatmpc_cli.cli.common import summary_table
from chatmpc_cli.controller import Controller
from chatmpc_cli.environment_file import load_environment
from chatmpc_cli.episode import run_episode
from chatmpc_cli.plant import Plant
from conftest import PAPER_TRIALS, chatmpc

SQUEEZE = {"vase": 0.2, "toy": 0.4}      # B, trial 2: the robot passes between a vase and the toy


def _summary_text(env, episode) -> str:
    console = Console(record=True, width=120)
    console.print(summary_table(env, episode))
    return console.export_text()


def test_prediction_matrices_roll_the_plant_forward():
    env = load_environment("B")
    ctrl = Controller(env)
    rng = np.random.default_rng(0)
    x0, U = rng.normal(size=4), rng.uniform(-1, 1, (ctrl.N, 2))
    plant, x, rolled = Plant(env.controller.dt), x0, []
    for u in U:
        x = plant.step(x, u)
        rolled.append(x)
    assert np.allclose(ctrl.predict(x0, U), rolled, atol=1e-12)


def test_a_step_stopped_on_the_iteration_cap_is_reported():
    env = load_environment("B")
    capped = run_episode(env, SQUEEZE, controller=Controller(env, max_iterations=1))
    assert capped.unconverged_steps > 0
    assert not capped.converged.all()
    record = capped.to_dict()
    assert record["converged"] == capped.converged.tolist()
    assert record["unconverged_steps"] == capped.unconverged_steps
    assert f"{capped.unconverged_steps} steps stopped before the SCP converged" in _summary_text(env, capped)

    free = run_episode(env, SQUEEZE, controller=Controller(env))
    assert free.converged.all() and free.unconverged_steps == 0
    assert "not converged" not in _summary_text(env, free)


def test_a_step_stopped_on_the_cap_returns_the_safest_plan_it_has():
    """With one SCP iteration the iterate often violates rows it has not seen yet; the shifted
    previous plan is then returned instead, so the robot may stall but stays safe.  (The SCP
    alone: Newton's answers take the robot elsewhere, see the next test.)"""
    env = load_environment("B")
    capped = run_episode(env, SQUEEZE, controller=Controller(env, max_iterations=1, newton=False))
    assert capped.unconverged_steps > 0
    assert capped.softened_steps == 0
    assert np.all(capped.min_clearance > 0)


def _closed_loop_shortfall(env, episode) -> float:
    """Largest h_j(x(k+1)) shortfall below (1 - gamma_j) h_j(x(k)) along the driven path (units of h)."""
    gamma = env.gamma_vector(episode.gamma)
    centers = np.array([o.position for o in env.obstacles])
    margins = np.array([o.margin for o in env.obstacles])
    h = ((episode.states[:, None, :2] - centers) ** 2).sum(2) - margins**2
    return float(np.max((1 - gamma) * h[:-1] - h[1:], initial=0.0))


def test_capped_steps_with_newton_keep_the_robot_safe():
    """With Newton's answers between capped SCP steps the robot gets further into the squeeze,
    where a capped step's plan may miss rows late in the horizon; the path driven keeps the barrier."""
    env = load_environment("B")
    capped = run_episode(env, SQUEEZE, controller=Controller(env, max_iterations=1))
    assert capped.unconverged_steps > 0
    assert _closed_loop_shortfall(env, capped) <= 1e-9
    assert np.all(capped.min_clearance > 0)


def _broken_check(self, x):
    raise AttributeError("'DefaultSolver' object has no attribute 'update'")


def direct_and_fallback(env, monkeypatch) -> tuple[Controller, Controller]:
    """A controller on the direct path and one that fell back to cvxpy's own solve."""
    direct = Controller(env)
    monkeypatch.setattr(subproblem_clarabel.ClarabelSubproblem, "check", _broken_check)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        fallback = Controller(env)
    return direct, fallback


def test_fallback_warns_in_one_line(monkeypatch):
    monkeypatch.setattr(subproblem_clarabel.ClarabelSubproblem, "check", _broken_check)
    with pytest.warns(RuntimeWarning) as caught:
        ctrl = Controller(load_environment("A"))
    assert ctrl.backend == "cvxpy"
    (warning,) = [w for w in caught if "cvxpy" in str(w.message)]
    message = str(warning.message)
    assert "\n" not in message and "has no attribute 'update'" in message


@pytest.mark.parametrize("env_name", ["A", "B"])
def test_fallback_path_gives_the_direct_paths_episodes(env_name, monkeypatch):
    """The cvxpy path (condensed model, cvxpy's own solve) follows the direct one.

    Both solve the same subproblems to Clarabel's 1e-10 duality gap, in different
    forms (condensed and sparse); their plans differ by about 1e-6 on squeeze
    steps, their closed loops by at most 3e-6 here.
    """
    env = load_environment(env_name)
    direct, fallback = direct_and_fallback(env, monkeypatch)
    assert direct.backend == "direct" and fallback.backend == "cvxpy"
    for gamma in PAPER_TRIALS:
        a = run_episode(env, gamma, controller=direct)
        b = run_episode(env, gamma, controller=fallback)
        assert a.steps == b.steps
        assert np.max(np.abs(a.states - b.states)) < 1e-5, gamma


def test_an_overflowing_dt_falls_back_without_a_traceback(tmp_path):
    """dt = 1e300 makes the predicted states overflow: the controller warns once and falls back;
    an environment file asking for it is refused up front, naming the field and the limit."""
    import dataclasses

    env = load_environment("A")
    huge = dataclasses.replace(env, controller=dataclasses.replace(env.controller, dt=1e300, max_steps=5))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        ctrl = Controller(huge)
    lines = [str(w.message) for w in caught]
    assert len(lines) == 1 and "cvxpy" in lines[0] and "overflow" in lines[0] and "\n" not in lines[0]
    episode = run_episode(huge, controller=ctrl)
    assert episode.steps == 5 and not episode.reached_goal

    path = tmp_path / "huge-dt.yaml"
    path.write_text(
        "start: [-5.0, -5.0, 0.0, 0.0]\ngoal: [0.0, 0.0]\n"
        "obstacles:\n  - {type: vase, position: [-1.0, -3.0], margin: 0.5}\n"
        "controller: {dt: 1.0e+300, max_steps: 5}\n"
    )
    result = chatmpc("run", "--env", path, "--out", tmp_path / "out", cwd=tmp_path)
    assert result.returncode == 2 and "Traceback" not in result.stderr + result.stdout
    assert "controller.dt" in result.stderr and len(result.stderr.strip().splitlines()) == 1


def test_the_summary_says_how_many_steps_newton_answered_and_the_scp_alone_none():
    env = load_environment("A")
    with_newton = run_episode(env, {"vase": 0.4, "toy": 0.4}, Controller(env))
    scp_alone = run_episode(env, {"vase": 0.4, "toy": 0.4}, Controller(env, newton=False))
    answered = int(np.sum(with_newton.iterations == 0))
    assert answered > 0 and np.all(scp_alone.iterations >= 1)
    assert f"({answered} steps: Newton's method from the warm start)" in " ".join(_summary_text(env, with_newton).split())
    assert "Newton" not in _summary_text(env, scp_alone)
