"""The convexified SCP step must agree with an independent solve of the exact problem.

The exact MPC-CBF problem is nonconvex; here it is solved from scratch with
scipy's SLSQP from several starting points (the best feasible result kept),
with its own prediction model built from the plant matrices.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import Bounds, NonlinearConstraint, minimize

from chatmpc_cli.controller import Controller
from chatmpc_cli.environment_file import load_environment
from chatmpc_cli.episode import run_episode
from chatmpc_cli.plant import matrices


class ExactProblem:
    """min J(U) s.t. h_j(p(i+1)) >= (1 - gamma_j) h_j(p(i)), |u| <= u_max, by SLSQP."""

    def __init__(self, env, x0, gamma):
        cfg = env.controller
        self.N = cfg.horizon
        A, B = matrices(cfg.dt)
        self.A, self.B = A, B
        self.x0 = np.asarray(x0, float)
        self.goal = env.x_goal
        self.Q, self.R, self.P = map(np.asarray, (cfg.Q, cfg.R, cfg.P))
        self.c = np.array([o.position for o in env.obstacles])
        self.r2 = np.array([o.margin for o in env.obstacles]) ** 2
        self.keep = 1.0 - np.asarray(gamma, float)
        self.u_max = cfg.u_max

    def states(self, U):
        U = U.reshape(self.N, 2)
        xs, x = [], self.x0
        for u in U:
            x = self.A @ x + self.B @ u
            xs.append(x)
        return np.array(xs)

    def cost(self, U):
        X = self.states(U)
        e = X - self.goal
        return float(np.sum(e * e * self.Q) + np.sum(U.reshape(-1, 2) ** 2 * self.R) + np.sum(e[-1] ** 2 * self.P))

    def _sensitivity(self):
        """dX/dU: x(i+1) depends on u(0..i); built by stepping unit inputs."""
        N = self.N
        S = np.zeros((N, 4, 2 * N))
        for i in range(N):
            prev = S[i - 1] if i else np.zeros((4, 2 * N))
            S[i] = self.A @ prev
            S[i][:, 2 * i : 2 * i + 2] += self.B
        return S

    def cost_grad(self, U):
        S = self._sensitivity()
        e = self.states(U) - self.goal
        w = e * self.Q
        w[-1] += e[-1] * self.P
        return 2 * np.einsum("nd,ndk->k", w, S) + 2 * (U.reshape(-1, 2) * self.R).ravel()

    def barrier_jac(self, U):
        S = self._sensitivity()[:, :2, :]                                 # dp(1..N)/dU
        S = np.concatenate([np.zeros((1, 2, 2 * self.N)), S])             # p(0) is fixed
        p = np.vstack([self.x0[:2], self.states(U)[:, :2]])
        dh = 2 * np.einsum("njd,ndk->njk", p[:, None, :] - self.c, S)      # (N+1, J, 2N)
        return (dh[1:] - self.keep[None, :, None] * dh[:-1]).reshape(-1, 2 * self.N)

    def barrier(self, U):
        p = np.vstack([self.x0[:2], self.states(U)[:, :2]])            # p(0..N)
        h = np.sum((p[:, None, :] - self.c) ** 2, axis=-1) - self.r2     # (N+1, J)
        return (h[1:] - self.keep * h[:-1]).ravel()

    def solve(self, starts):
        """Best feasible end point of SLSQP and trust-constr from every start."""
        best_U, best_J = None, np.inf
        for U0 in starts:
            U0 = np.clip(U0.ravel(), -self.u_max, self.u_max)
            runs = [
                minimize(
                    self.cost, U0, jac=self.cost_grad, method="SLSQP",
                    bounds=[(-self.u_max, self.u_max)] * (2 * self.N),
                    constraints=[{"type": "ineq", "fun": self.barrier, "jac": self.barrier_jac}],
                    options={"ftol": 1e-12, "maxiter": 1000},
                ),
                minimize(
                    self.cost, U0, jac=self.cost_grad, method="trust-constr",
                    bounds=Bounds(-self.u_max, self.u_max),
                    constraints=[NonlinearConstraint(self.barrier, 0.0, np.inf, jac=self.barrier_jac)],
                    options={"gtol": 1e-10, "xtol": 1e-12, "maxiter": 3000},
                ),
            ]
            for res in runs:
                # keep every feasible end point, even when a method stops on its line search
                if self.barrier(res.x).min() > -1e-6 and res.fun < best_J:
                    best_U, best_J = res.x.reshape(self.N, 2), float(res.fun)
        assert best_U is not None, "no starting point gave a feasible exact solution"
        return best_U, best_J


def _states_along_a_run(env, gamma, every=4):
    episode = run_episode(env, gamma)
    return episode.states[1:-1:every]


CASES = [("A", {"vase": 0.4, "toy": 0.4}), ("A", {"vase": 0.2, "toy": 0.8}), ("B", {"vase": 0.2, "toy": 0.4})]


@pytest.mark.parametrize("env_name,gamma", CASES)
def test_scp_step_matches_exact_nonconvex_solve(env_name, gamma):
    """Along a closed-loop run, every few steps the controller's plan (warm-started
    from the previous step, as in use) is compared with the exact problem's best solution."""
    import warnings

    env = load_environment(env_name)
    g = env.gamma_vector(gamma)
    ctrl = Controller(env)
    rng = np.random.default_rng(1)
    x = np.array(env.start, float)
    compared = 0
    for k in range(env.controller.max_steps):
        step = ctrl.step(x, g)
        if k % 4 == 0:
            exact = ExactProblem(env, x, g)
            starts = [np.zeros((ctrl.N, 2)), rng.uniform(-1, 1, (ctrl.N, 2)) * env.controller.u_max]
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                U_exact, J_exact = exact.solve(starts)
            J_scp = exact.cost(step.U)
            assert exact.barrier(step.U).min() > -1e-6, "SCP plan violates the exact barrier"
            assert abs(J_scp - J_exact) <= 1e-3 * max(1.0, abs(J_exact)), (k, x, J_scp, J_exact)
            assert np.max(np.abs(step.U - U_exact)) <= 1e-3, (k, x, step.U - U_exact)
            compared += 1
        x = ctrl.A @ x + ctrl.B @ step.u
        if np.linalg.norm(x - env.x_goal) < env.controller.goal_tolerance:
            break
    assert compared >= 5


def test_direct_clarabel_path_matches_cvxpy_solve():
    env = load_environment("B")
    g = env.gamma_vector({"vase": 0.2, "toy": 0.8})
    direct, reference = Controller(env), Controller(env, backend="cvxpy")
    for x in _states_along_a_run(env, {"vase": 0.2, "toy": 0.8}, every=6):
        a, b = direct.step(x, g), reference.step(x, g)
        # same model, same answer up to the solver's accuracy
        assert np.max(np.abs(a.U - b.U)) < 1e-4
        assert abs(a.cost - b.cost) <= 1e-6 * abs(b.cost)


def test_infeasible_barrier_is_softened_and_reported():
    env = load_environment("A")
    ctrl = Controller(env)
    # Heading straight at the vase at 4 m/s, 0.3 m from its margin: no input in the box can keep h >= 0.
    x = np.array([-1.0, -3.0 - 0.8, 0.0, 4.0])
    step = ctrl.step(x, env.gamma_vector({"vase": 0.1, "toy": 0.4}))
    assert step.violation > 1e-3
    assert np.all(np.abs(step.u) <= env.controller.u_max + 1e-7)
    assert step.u[1] < -0.99            # brakes as hard as it can


def test_gamma_outside_unit_interval_is_rejected():
    from chatmpc_cli.controller import check_gamma
    from chatmpc_cli.environment import ConfigError

    with pytest.raises(ConfigError, match=r"\[0.01, 1\]"):
        check_gamma(np.array([0.4, 1.5]), names=("vase", "toy"))
    with pytest.raises(ConfigError):
        check_gamma(np.array([0.0, 0.5]))
