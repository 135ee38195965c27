"""Newton's method on the KKT conditions (newton.py): what it returns is a KKT point of the exact problem.

Checked independently of newton.py: the exact problem's barrier rows, their
Jacobian and the cost gradient come from test_controller_exact.ExactProblem (a
prediction model of its own), and the multipliers from a non-negative least
squares fit of the cost gradient by the active constraints' gradients.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import nnls

from chatmpc_cli.controller import Controller
from chatmpc_cli.environment_file import load_environment
from chatmpc_cli.newton import NewtonKKT
from test_controller_exact import ExactProblem

SQUEEZE = ("B", {"vase": 0.2, "toy": 0.4})


def _kkt_residual(exact: ExactProblem, U: np.ndarray) -> float:
    """Stationarity residual of the best non-negative multipliers on the active rows and bounds."""
    u = U.ravel()
    g = exact.barrier(u)
    assert g.min() > -1e-8, "infeasible"
    assert np.abs(u).max() <= exact.u_max + 1e-12
    active = g <= 1e-7
    columns = [exact.barrier_jac(u)[active].T]                              # d g / dU, rows active
    at_bound = np.abs(u) >= exact.u_max - 1e-9
    columns.append(-np.diag(np.sign(u))[:, at_bound])                        # d(u_max - |u|) / dU
    G = np.hstack(columns)
    grad = exact.cost_grad(u)
    if not G.shape[1]:                      # nothing active (scipy's nnls crashes on no columns)
        return np.linalg.norm(grad) / max(1.0, np.linalg.norm(grad))
    _, residual = nnls(G, grad)                                              # grad = G' mu, mu >= 0
    return residual / max(1.0, np.linalg.norm(grad))


def _states(env, gamma, count=12):
    ctrl = Controller(env, newton=False, tolerance=1e-9, max_iterations=200)
    g = env.gamma_vector(gamma)
    x, out = np.array(env.start, float), []
    for _ in range(env.controller.max_steps):
        step = ctrl.step(x, g)
        out.append((x.copy(), step.U))
        x = ctrl.A @ x + ctrl.B @ step.u
        if np.linalg.norm(x - env.x_goal) < env.controller.goal_tolerance:
            break
    return out[:: max(1, len(out) // count)], ctrl


def test_newton_from_the_scp_plan_finds_the_same_kkt_point():
    env_name, gamma = SQUEEZE
    env = load_environment(env_name)
    g = env.gamma_vector(gamma)
    states, ctrl = _states(env, gamma)
    newton = NewtonKKT(ctrl.pred, ctrl.centers, ctrl.margins)
    found = 0
    for x, U_scp in states:
        exact = ExactProblem(env, x, g)
        active = exact.barrier(U_scp.ravel()).reshape(ctrl.N, ctrl.J) <= 1e-6
        kkt = newton.solve(x, g, U_scp, active)
        if kkt is None:
            # refused only at (nearly) a vertex: the active rows i >= 1 and the inputs on their
            # bound leave at most one free direction, where the active set is degenerate
            pinned = active[1:].sum() + np.sum(np.abs(U_scp) >= env.controller.u_max * (1 - 1e-7))
            assert pinned >= 2 * ctrl.N - 1
            continue
        found += 1
        assert _kkt_residual(exact, kkt.U) < 1e-8
        assert np.max(np.abs(kkt.U - U_scp)) < 1e-4            # the SCP's point, to its tolerance
        assert kkt.multipliers.min() >= 0.0
    assert found >= 0.75 * len(states)


def test_a_wrong_guess_is_corrected_or_refused():
    """From plans and active sets that are not the answer, whatever comes back is a KKT point."""
    env_name, gamma = SQUEEZE
    env = load_environment(env_name)
    g = env.gamma_vector(gamma)
    states, ctrl = _states(env, gamma)
    newton = NewtonKKT(ctrl.pred, ctrl.centers, ctrl.margins)
    rng = np.random.default_rng(3)
    answered = refused = 0
    for x, U_scp in states:
        exact = ExactProblem(env, x, g)
        for _ in range(6):
            U0 = np.clip(U_scp + rng.normal(0.0, 0.3, U_scp.shape), -1.0, 1.0)
            guess = rng.random((ctrl.N, ctrl.J)) < 0.15
            kkt = newton.solve(x, g, U0, guess)
            if kkt is None:
                refused += 1
                continue
            answered += 1
            assert _kkt_residual(exact, kkt.U) < 1e-8
    assert answered and refused             # both happen: the test sees corrections and refusals


@pytest.mark.parametrize("newton", [True, False])
def test_the_controller_with_and_without_newton_follows_the_same_closed_loop(newton):
    env_name, gamma = SQUEEZE
    env = load_environment(env_name)
    from chatmpc_cli.episode import run_episode

    tight = run_episode(env, gamma, controller=Controller(env, newton=False, tolerance=1e-9, max_iterations=200))
    episode = run_episode(env, gamma, controller=Controller(env, newton=newton))
    assert episode.steps == tight.steps and episode.converged.all()
    assert np.max(np.abs(episode.states - tight.states)) < 1e-5
