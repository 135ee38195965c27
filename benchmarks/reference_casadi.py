"""Reference MPC-CBF controller: the exact nonconvex problem solved by IPOPT.

This module is used only by the benchmarks, to check ChatMPC's own controller
against an independent solution of the same optimization problem (paper,
sections II-B, II-C and IV):

    minimize   sum_{i=1..N} x~(k+i)' Q x~(k+i) + u(k+i-1)' R u(k+i-1) + x~(k+N)' P x~(k+N)
    subject to x(k+i+1) = A x(k+i) + B u(k+i),   x(k|k) = x(k),
               |u(k+i)| <= u_max elementwise,
               h_j(x(k+i+1)) - h_j(x(k+i)) >= -gamma_{m(j)} h_j(x(k+i))
                   for every obstacle j and i = 0..N-1,

with x~ = x - [goal, 0, 0] and h_j(x) = ||p - p_j||^2 - R_j^2.  The barrier
constraints are kept exactly as written (quadratic in the predicted
positions), so the problem is a nonconvex quadratically constrained program.

The i = 0 barrier constraints involve only x(k) and the position of
x(k+1|k) = p(k) + dt v(k), which no input can change: they are constants of
the step.  They are therefore checked outside the solver (a violation beyond
1e-6 marks the step infeasible, ``ok`` False) instead of being handed to
IPOPT, which otherwise reports "infeasible" whenever the round-off left by
the previous step's solution (about 1e-8, where that constraint was active
as its i = 1 constraint) makes one of them slightly negative.  Whenever the
problem is feasible this changes nothing about its solution.

The NLP is built once per environment with CasADi and parameterised by the
measured state and the per-obstacle gamma; each step warm-starts IPOPT from
the previous input sequence shifted by one step.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

try:
    import casadi as ca
except ImportError as exc:  # pragma: no cover - depends on the optional extra
    raise ImportError(
        "the reference controller needs CasADi; install it with pip install '.[bench]'"
    ) from exc

_ROOT = Path(__file__).resolve().parents[1]
if str(_ROOT) not in sys.path:
    sys.path.insert(0, str(_ROOT))

from chatmpc_cli.plant import matrices  # noqa: E402

BARRIER_SLACK = 1e-6   # tolerance when checking a trajectory against the barrier
_SUCCESS = {"Solve_Succeeded", "Solved_To_Acceptable_Level"}


class ReferenceController:
    """IPOPT solution of the exact MPC-CBF problem of one environment.

    Built once (symbolic problem and solvers); :meth:`step` then only fills in
    the measured state and gamma and calls a prebuilt solver.

    ``shooting="single"`` keeps only the inputs as decision variables (the
    predicted states are expressions of x(k) and U); ``"multiple"`` adds the
    predicted states with the dynamics as equality constraints.  Both describe
    the same problem.

    Each step first solves the problem as stated, warm-started from the
    previous input sequence shifted by one step, then (if IPOPT fails) from a
    cold start.  Along some closed-loop trajectories the feasible set shrinks
    to almost nothing (the robot rides the barrier of two obstacles at once
    with saturated inputs) and IPOPT reports the problem infeasible by about
    1e-8.  Only then is the exact l1 penalty form solved: the barrier
    constraints get non-negative slacks s charged rho * sum(s) in the cost,
    which has the same solution whenever the problem is feasible and rho
    exceeds the multipliers, and otherwise the least-violating one.  The step
    counts as solved (``ok``) if that solution violates no barrier constraint
    by more than 1e-6.  The time of every attempt is counted.
    """

    def __init__(self, env, tol: float = 1e-8, shooting: str = "single", penalty: float = 1e5):
        if shooting not in ("single", "multiple"):
            raise ValueError("shooting must be 'single' or 'multiple'")
        cfg = env.controller
        self.env = env
        self.shooting = shooting
        self.N = N = int(cfg.horizon)
        self.u_max = float(cfg.u_max)
        self.n_obs = M = len(env.obstacles)
        self.x_goal = np.array([env.goal[0], env.goal[1], 0.0, 0.0])
        A, B = matrices(cfg.dt)
        self.A, self.B = A, B
        Q = ca.DM(np.diag(cfg.Q))
        R = ca.DM(np.diag(cfg.R))
        P = ca.DM(np.diag(cfg.P))
        Ad, Bd = ca.DM(A), ca.DM(B)

        U = ca.SX.sym("U", 2, N)      # u(k|k) .. u(k+N-1|k)
        x0 = ca.SX.sym("x0", 4)       # measured state x(k)
        gam = ca.SX.sym("gamma", M)   # gamma_{m(j)} per obstacle
        xg = ca.DM(self.x_goal)
        Xv = ca.SX.sym("X", 4, N) if shooting == "multiple" else None

        def h(j, x):
            c = env.obstacles[j].position
            r = env.obstacles[j].margin
            return (x[0] - c[0]) ** 2 + (x[1] - c[1]) ** 2 - r**2

        cost = 0
        dynamics = []
        barriers = []
        prev = x0
        for i in range(N):
            ui = U[:, i]
            if Xv is not None:
                xi = Xv[:, i]
                dynamics.append(xi - (Ad @ prev + Bd @ ui))
            else:
                xi = Ad @ prev + Bd @ ui
            if i > 0:  # i = 0 is a constant of the step, see the module docstring
                for j in range(M):
                    # h_j(x(k+i+1)) - (1 - gamma) h_j(x(k+i)) >= 0
                    barriers.append(h(j, xi) - (1 - gam[j]) * h(j, prev))
            e = xi - xg
            cost += ca.dot(e, Q @ e) + ca.dot(ui, R @ ui)
            prev = xi
        e = prev - xg
        cost += ca.dot(e, P @ e)

        # w = [U (column-major: u0, u1, ...), X if multiple shooting]
        w = ca.reshape(U, -1, 1)
        if Xv is not None:
            w = ca.vertcat(w, ca.reshape(Xv, -1, 1))
        dyn = ca.vertcat(*dynamics)
        bar = ca.vertcat(*barriers)
        p = ca.vertcat(x0, gam)
        self.n_w = w.shape[0]
        self.n_dyn = dyn.shape[0]
        self.n_bar = bar.shape[0]

        opts = {
            "ipopt.print_level": 0,
            "ipopt.sb": "yes",
            "ipopt.tol": tol,
            "ipopt.constr_viol_tol": tol,
            "ipopt.max_iter": 1000,
            "print_time": False,
        }
        self.solver = ca.nlpsol(
            "mpc_cbf", "ipopt", {"x": w, "p": p, "f": cost, "g": ca.vertcat(dyn, bar)}, opts
        )
        S = ca.SX.sym("s", self.n_bar)
        self.soft_solver = ca.nlpsol(
            "mpc_cbf_l1",
            "ipopt",
            {"x": ca.vertcat(w, S), "p": p, "f": cost + penalty * ca.sum1(S), "g": ca.vertcat(dyn, bar + S)},
            opts,
        )
        self.barrier_values = ca.Function("barriers", [w, p], [bar])

        n_x = self.n_w - 2 * N
        self.lbw = np.concatenate([np.full(2 * N, -self.u_max), np.full(n_x, -np.inf)])
        self.ubw = np.concatenate([np.full(2 * N, self.u_max), np.full(n_x, np.inf)])
        self.lbg = np.zeros(self.n_dyn + self.n_bar)
        self.ubg = np.concatenate([np.zeros(self.n_dyn), np.full(self.n_bar, np.inf)])
        self.last_iterations = 0
        self.last_attempts = 0
        self.last_soft = False
        self.clock = time.perf_counter      # what step() times its solver calls with
        self.reset()

    def reset(self) -> None:
        """Forget the previous solution (the next step starts cold)."""
        self._U = None

    def _guess(self, x: np.ndarray, Ug: np.ndarray) -> np.ndarray:
        if self.shooting == "single":
            return Ug.reshape(-1)
        Xg = np.empty((self.N, 4))
        xi = x
        for i in range(self.N):
            xi = self.A @ xi + self.B @ Ug[i]
            Xg[i] = xi
        return np.concatenate([Ug.reshape(-1), Xg.reshape(-1)])

    def step(self, x, gamma_vec):
        """Solve at measured state ``x``; return (u, U, seconds, ok).

        ``seconds`` is the wall time of the solver call(s) only.
        """
        x = np.asarray(x, dtype=float)
        p = np.concatenate([x, np.asarray(gamma_vec, dtype=float)])
        guesses = [np.zeros((self.N, 2))]
        if self._U is not None:
            guesses.insert(0, np.vstack([self._U[1:], self._U[-1:]]))
        seconds = 0.0
        self.last_iterations = self.last_attempts = 0
        self.last_soft = False
        solved = False
        for Ug in guesses:
            t0 = self.clock()
            sol = self.solver(
                x0=self._guess(x, Ug), p=p, lbx=self.lbw, ubx=self.ubw, lbg=self.lbg, ubg=self.ubg
            )
            seconds += self.clock() - t0
            solved = self._account(self.solver)
            if solved:
                break
        if solved:
            w = np.asarray(sol["x"]).reshape(-1)
        else:
            self.last_soft = True
            w0 = np.concatenate([self._guess(x, guesses[0]), np.zeros(self.n_bar)])
            t0 = self.clock()
            sol = self.soft_solver(
                x0=w0,
                p=p,
                lbx=np.concatenate([self.lbw, np.zeros(self.n_bar)]),
                ubx=np.concatenate([self.ubw, np.full(self.n_bar, np.inf)]),
                lbg=self.lbg,
                ubg=self.ubg,
            )
            seconds += self.clock() - t0
            self._account(self.soft_solver)
            w = np.asarray(sol["x"]).reshape(-1)[: self.n_w]
            worst = float(np.min(np.asarray(self.barrier_values(w, p)), initial=0.0))
            solved = worst >= -BARRIER_SLACK
        U = np.clip(w[: 2 * self.N].reshape(self.N, 2), -self.u_max, self.u_max)
        self._U = U
        ok = solved and self.first_barrier_holds(x, gamma_vec)
        return U[0].copy(), U, seconds, ok

    def _account(self, solver) -> bool:
        stats = solver.stats()
        self.last_iterations += int(stats["iter_count"])
        self.last_attempts += 1
        return stats["return_status"] in _SUCCESS

    def first_barrier_holds(self, x, gamma_vec) -> bool:
        """The i = 0 barrier constraints (constants of the step) hold within 1e-6."""
        x = np.asarray(x, dtype=float)
        p1 = x[:2] + self.env.controller.dt * x[2:]
        for j, ob in enumerate(self.env.obstacles):
            if ob.h(p1) < (1 - gamma_vec[j]) * ob.h(x[:2]) - BARRIER_SLACK:
                return False
        return True

    def iterations(self) -> int:
        """IPOPT iterations of the last step (all attempts)."""
        return self.last_iterations


def closed_loop_cost(env, states: np.ndarray, inputs: np.ndarray) -> float:
    """Sum over executed steps of x~(k+1)' Q x~(k+1) + u(k)' R u(k)."""
    cfg = env.controller
    xg = np.array([env.goal[0], env.goal[1], 0.0, 0.0])
    e = np.asarray(states)[1:] - xg
    u = np.asarray(inputs)
    return float(np.sum(e * e * np.asarray(cfg.Q)) + np.sum(u * u * np.asarray(cfg.R)))


def barrier_violations(env, states: np.ndarray, gamma_vec, failed=None) -> int:
    """Steps where the solver failed or some h_j(x(k+1)) < (1 - gamma) h_j(x(k)) - 1e-6."""
    states = np.asarray(states)
    count = 0
    for k in range(len(states) - 1):
        bad = bool(failed[k]) if failed is not None else False
        for j, ob in enumerate(env.obstacles):
            h0 = ob.h(states[k, :2])
            h1 = ob.h(states[k + 1, :2])
            if h1 < (1 - gamma_vec[j]) * h0 - BARRIER_SLACK:
                bad = True
        count += bad
    return count


def min_clearance(env, states: np.ndarray) -> list[float]:
    """Smallest distance minus margin over the trajectory, per obstacle."""
    pos = np.asarray(states)[:, :2]
    return [float(np.min(ob.clearance(pos))) for ob in env.obstacles]


def run_reference_episode(env, gamma: dict, controller: ReferenceController | None = None) -> dict:
    """Closed-loop run of the reference from ``env.start`` to the goal (or max_steps)."""
    cfg = env.controller
    ctrl = controller if controller is not None else ReferenceController(env)
    ctrl.reset()
    gamma_vec = env.gamma_vector(gamma)
    A, B = matrices(cfg.dt)
    xg = np.array([env.goal[0], env.goal[1], 0.0, 0.0])
    x = np.asarray(env.start, dtype=float)
    states, inputs, seconds, failed, iters, retries, soft = [x.copy()], [], [], [], [], [], []
    for _ in range(cfg.max_steps):
        if np.linalg.norm(x - xg) < cfg.goal_tolerance:
            break
        u, _U, s, ok = ctrl.step(x, gamma_vec)
        x = A @ x + B @ u
        states.append(x.copy())
        inputs.append(u)
        seconds.append(s)
        failed.append(not ok)
        iters.append(ctrl.iterations())
        retries.append(ctrl.last_attempts - 1)
        soft.append(ctrl.last_soft)
    states = np.array(states)
    inputs = np.array(inputs).reshape(-1, 2)
    return {
        "states": states,
        "inputs": inputs,
        "reached_goal": bool(np.linalg.norm(states[-1] - xg) < cfg.goal_tolerance),
        "steps": len(inputs),
        "step_seconds": np.array(seconds),
        "solver_iterations": np.array(iters),
        "solver_failures": int(sum(failed)),
        "failed_steps": np.array(failed, dtype=bool),
        "solver_retries": int(sum(retries)),
        "penalty_steps": int(sum(soft)),
        "cost": closed_loop_cost(env, states, inputs),
        "min_clearance": min_clearance(env, states),
        "barrier_violations": barrier_violations(env, states, gamma_vec, failed),
    }


if __name__ == "__main__":  # quick look: python benchmarks/reference_casadi.py
    from chatmpc_cli.environment_file import load_environment

    for name in ("A", "B"):
        env = load_environment(name)
        ctrl = ReferenceController(env, shooting=sys.argv[1] if len(sys.argv) > 1 else "single")
        for theta in ((0.4, 0.4), (0.2, 0.4), (0.2, 0.8)):
            gamma = {"vase": theta[0], "toy": theta[1]}
            r = run_reference_episode(env, gamma, ctrl)
            print(
                f"{name} vase={theta[0]} toy={theta[1]}: steps={r['steps']} goal={r['reached_goal']} "
                f"median={np.median(r['step_seconds']) * 1e3:.2f} ms "
                f"p90={np.percentile(r['step_seconds'], 90) * 1e3:.2f} ms "
                f"cost={r['cost']:.3f} clearance={np.round(r['min_clearance'], 3).tolist()} "
                f"violations={r['barrier_violations']} failures={r['solver_failures']} "
                f"retries={r['solver_retries']} penalty={r['penalty_steps']} iters(median)={np.median(r['solver_iterations']):.0f}"
            )
