"""The controller C_theta: MPC with discrete-time control barrier functions (MPC-CBF).

At each step the controller solves, from the measured state x(k),

    min  sum_{i=1..N} x~(k+i)' Q x~(k+i) + u(k+i-1)' R u(k+i-1)  +  x~(k+N)' P x~(k+N)
    s.t. x(k+i+1) = A x(k+i) + B u(k+i),   |u| <= u_max,
         h_j(x(k+i+1)) >= (1 - gamma_{m(j)}) h_j(x(k+i))     for every obstacle j, i = 0..N-1,

with h_j(x) = ||p - p_j||^2 - R_j^2 and x~ = x - [goal, 0, 0].  The barrier rows
are not convex.  Sequential convex programming (SCP) solves a sequence of
subproblems in which each row is a second-order cone inside the true row,
linearized around the previous plan (subproblem.py): every iterate is safe, and
a fixed point is a KKT point of the exact problem.

A step (see the README's "Controller speed"):

1. warm start: the previous plan shifted by one step; Newton's method on the
   exact problem's KKT conditions, from it and the last plan's active rows
   (refinement.py, newton.py), is most often the answer already, and a
   verified strict local minimum when it is;
2. SCP iterations, each solving the subproblem of the working set of rows
   (those active in the last plan) linearized around the current plan;
3. working-set growth: a row left out must come out strictly inactive in the
   exact problem, otherwise it joins and the subproblem is solved again;
4. convergence: without active rows the plan is the relaxed optimum, hence
   exact; with active rows, once the direction from each row's obstacle to its
   position no longer turns, the linearization is exact there and the plan is a
   KKT point of the exact problem.  Between iterations the linearization
   directions are extrapolated (Anderson acceleration), and near convergence
   Newton's method is tried from the iterate's active rows, which converges
   quadratically where the SCP converges linearly;
5. violation accounting: when no plan keeps every rate the rows are softened
   (exact L1 penalty) with their margin rows (h >= 0) beside them, hard where
   possible, so the rates give way before the margins; the exact shortfall of
   the returned plan is reported;
6. next working set: the rows close to active now, one step earlier.
"""

from __future__ import annotations

import time
import warnings
from contextlib import nullcontext
from dataclasses import dataclass

import numpy as np

from .environment import ConfigError, Environment
from .newton import NewtonKKT
from .plan import VIOLATION_TOLERANCE, Outcome, Plan, safest, shifted, violation
from .prediction import prediction
from .refinement import Refinement
from .subproblem import MARGIN_PENALTY, Anderson, Geometry, wrap
from .theta import gamma_problem

__all__ = ["VIOLATION_TOLERANCE", "Controller", "StepResult", "check_gamma"]

# A row left out of the working set must have at least this residual (units of h).
ACTIVE_MARGIN = 1e-5
# A cone is active when its residual is at most this (metres; the solver's accuracy is about 1e-8).
CONE_ACTIVE = 1e-6
# SCP stops once the direction from every active row's obstacle to its position
# has turned less than this (radians) from the linearization's: the plan is then
# a KKT point of the exact problem.
NORMAL_TOLERANCE = 1e-5
# Rows this close to active (units of h) start the next step's working set.
WORKING_MARGIN = 1e-3
# When rows come out late, those this close to active (units of h) join with them;
# after this many late rounds in a step, every row does.
GROWTH_MARGIN = 0.1
GROWTH_ROUNDS = 8
# A softened row's slack below this (metres) is zero: the plan needed no softening.
SLACK_ZERO = 1e-7


@dataclass(frozen=True)
class StepResult:
    """One MPC step: the input to apply and what the solver saw."""

    u: np.ndarray            # u(k|k), shape (2,)
    U: np.ndarray            # u(k..k+N-1|k), shape (N, 2)
    X: np.ndarray            # x(k+1..k+N|k), shape (N, 4)
    cost: float              # J of the returned plan (without slack penalty)
    violation: float         # largest barrier shortfall of the plan, units of h (0 when safe)
    iterations: int          # SCP iterations
    seconds: float           # wall time of the whole step
    converged: bool          # False when the step stopped on the iteration cap or a solver failure


def check_gamma(gamma: np.ndarray, names=None) -> np.ndarray:
    """Barrier rates must lie in theta's bounds (see chatmpc_cli.theta)."""
    gamma = np.asarray(gamma, dtype=float)
    for k, g in enumerate(gamma):
        problem = gamma_problem(float(g))
        if problem:
            label = f" for {names[k]}" if names is not None else ""
            raise ConfigError(f"gamma{label} {problem}")
    return gamma


class Controller:
    """MPC-CBF solved by sequential convex programming; build once per environment.

    ``backend="direct"`` hands each subproblem to Clarabel directly
    (subproblem_clarabel.py); ``"cvxpy"`` states it in cvxpy and calls cvxpy's
    own solve (subproblem_cvxpy.py), which is also the fallback when the direct
    path fails its check.
    """

    def __init__(self, env: Environment, tolerance: float = NORMAL_TOLERANCE, max_iterations: int = 20,
                 backend: str = "direct", newton: bool = True):
        """tolerance: the convergence test's turn (radians); max_iterations: the SCP iteration cap;
        newton: try Newton's method on the exact KKT conditions (newton.py) before and between SCP iterations."""
        if backend not in ("direct", "cvxpy"):
            raise ValueError(f"unknown backend {backend!r}")
        self.env = env
        self.pred = prediction(env)
        self.N, self.A, self.B = self.pred.N, self.pred.A, self.pred.B
        self.u_max = self.pred.u_max
        self.tolerance = tolerance
        self.max_iterations = max_iterations
        self.centers = np.array([o.position for o in env.obstacles], float)     # (J, 2)
        self.margins = np.array([o.margin for o in env.obstacles], float)       # (J,)
        self.J = len(self.centers)
        self.M = (self.N - 1) * self.J                                          # rows i = 1..N-1
        self._finite = self.pred.finite
        self.refinement = (Refinement(NewtonKKT(self.pred, self.centers, self.margins), self._plan, self.pred.cost)
                           if newton and self._finite else None)
        self.subproblem = self._subproblem(backend)
        self.backend = self.subproblem.backend          # "cvxpy" also when the direct path fell back
        self.reset()

    def _subproblem(self, backend: str):
        from .subproblem_cvxpy import CvxpySubproblem

        if backend == "direct":
            try:
                from .subproblem_clarabel import ClarabelSubproblem

                direct = ClarabelSubproblem(self.pred)
                direct.check(np.asarray(self.env.start, float))
                return direct
            except Exception as exc:            # whatever breaks the direct path, the cvxpy one remains
                reason = " ".join(str(exc).split()) or type(exc).__name__
                warnings.warn(f"the direct Clarabel path is unavailable ({reason}); solving through cvxpy "
                              "instead, which is slower", RuntimeWarning, stacklevel=3)
        return CvxpySubproblem(self.pred, self.M)

    def reset(self, solvers: bool = False) -> None:
        """Forget the warm start (call between episodes).  With ``solvers`` also drop the
        Clarabel solvers kept from earlier solves: the next episode is then bitwise the same
        whatever ran before it (a study's users, on any worker)."""
        self._previous_U: np.ndarray | None = None
        self._working = np.zeros((self.N, self.J), bool)                  # rows (i, j); i = 0 unused
        if self.refinement is not None:
            self.refinement.reset()
        if solvers and hasattr(self.subproblem, "forget"):
            self.subproblem.forget()

    def predict(self, x: np.ndarray, U: np.ndarray) -> np.ndarray:
        """Predicted states x(k+1..k+N) (N, 4) under inputs U (N, 2)."""
        return self.pred.states(x, U)

    # ------------------------------------------------------------------ step
    def step(self, x: np.ndarray, gamma: np.ndarray, U_init: np.ndarray | None = None) -> StepResult:
        """One MPC step from measured state x with per-obstacle barrier rates gamma."""
        t0 = time.perf_counter()
        x = np.asarray(x, dtype=float)
        geometry = Geometry(self.centers, self.margins, np.asarray(gamma, float), x[:2])
        # an overflowing prediction (warned about at construction) fails every step, without more warnings
        with np.errstate(over="ignore", invalid="ignore") if not self._finite else nullcontext():
            warm = self._plan(x, geometry, self._warm_start(U_init))
            outcome = None
            if self.refinement is not None and U_init is None:
                outcome = self.refinement.from_last_active_set(x, geometry, warm)
            if outcome is None:
                outcome = self._scp(x, geometry, warm)
        plan = outcome.plan
        self._next_working_set(plan)
        if self.refinement is not None:
            self.refinement.remember(outcome)
        return StepResult(
            u=plan.U[0].copy(), U=plan.U, X=plan.X, cost=self.pred.cost(plan.X, plan.U),
            violation=violation(plan), iterations=outcome.iterations,
            seconds=time.perf_counter() - t0, converged=outcome.converged,
        )

    def _warm_start(self, U_init: np.ndarray | None) -> np.ndarray:
        """The given inputs, or the previous plan shifted by one step (last input repeated)."""
        if U_init is None:
            if self._previous_U is None:
                return np.zeros((self.N, 2))
            U_init = np.vstack([self._previous_U[1:], self._previous_U[-1:]])
        return np.clip(np.asarray(U_init, float), -self.u_max, self.u_max)

    def _plan(self, x: np.ndarray, geometry: Geometry, U: np.ndarray) -> Plan:
        X = self.pred.states(x, U)
        return Plan(U=U, X=X, residual=geometry.residual(geometry.h(X[:, :2])))

    def _scp(self, x, geometry: Geometry, warm: Plan) -> Outcome:
        """SCP iterations from the warm start, the working set growing when rows come out late.

        The plain step linearizes along the last checked plan (the warm start
        first), which is feasible for its own subproblem.  The step tried first
        extrapolates the directions (Anderson), or after a late round takes them
        from the plan the late rows came out of; when its subproblem has no
        solution the plain step is taken.
        """
        working, soft, rounds, base, accepted = self._working.copy(), False, 0, warm, None
        ri, rj = np.nonzero(working)
        plain = angle = geometry.angles(ri, rj, base.P)
        acceleration, tried = Anderson(), set()
        for iteration in range(1, self.max_iterations + 1):
            U, soft, angle, rows = self._solve(x, geometry, ri, rj, angle, plain, soft)
            if U is None:                                    # no answer at all (numerical failure)
                return Outcome(safest(accepted, warm), iteration, False)
            new = self._plan(x, geometry, U)
            late = self._late_rows(new, working)
            if late.any():                                   # working-set growth, then again
                rounds += 1
                working = self._grown(working, new, rounds)
                ri, rj = np.nonzero(working)
                angle, plain = geometry.angles(ri, rj, new.P), geometry.angles(ri, rj, base.P)
                acceleration = Anderson()
                continue
            accepted = base = new
            plain = angle + wrap(geometry.angles(ri, rj, new.P) - angle)
            cone = geometry.cone_residual(rows, new.P) <= CONE_ACTIVE if len(rows) else np.zeros(0, bool)
            if self._converged(rows, cone, plain - angle):
                return Outcome(new, iteration, True)
            if self.refinement is not None:
                refined = self.refinement.from_iterate(x, geometry, new, rows, cone, plain - angle, tried, iteration)
                if refined is not None:
                    return refined
            angle = acceleration.next(angle, plain)
        return Outcome(safest(accepted, warm), self.max_iterations, False)      # the iteration cap

    def _solve(self, x, geometry: Geometry, ri, rj, angle, plain, soft: bool):
        """The subproblem's inputs: (U or None, softened, the angles used, the rows).

        The hard subproblem along the given angles, else along the plain ones,
        else softened; softened, the next iteration stays softened unless every
        slack came out zero.
        """
        if not soft:
            for directions in (angle,) if angle is plain else (angle, plain):
                rows = geometry.rows(ri, rj, directions)
                solution = self.subproblem.solve(x, rows)
                if solution is not None:
                    return solution[0], False, directions, rows
        rows = geometry.rows(ri, rj, plain)
        solution = None
        for softened in (geometry.with_margin_rows(rows, np.inf),     # the rate gives way, then the margin
                         geometry.with_margin_rows(rows, MARGIN_PENALTY), rows):
            solution = self.subproblem.solve(x, softened, soft=True)
            if solution is None and softened.softened().all():   # feasible: once more, a solver set up anew
                solution = self.subproblem.solve(x, softened, soft=True, fresh=True)
            if solution is not None:
                break
        if solution is None:
            return None, True, plain, rows
        U, slack = solution
        return U, bool(len(slack) and np.max(slack) > SLACK_ZERO), plain, rows

    def _grown(self, working: np.ndarray, plan: Plan, rounds: int) -> np.ndarray:
        """The working set after a late round: with every row close to active in the plan, or,
        after a few rounds (the plan running into one obstacle after another), every row."""
        if rounds >= GROWTH_ROUNDS:
            grown = np.ones_like(working)
        else:
            grown = working | (plan.residual <= GROWTH_MARGIN)
        grown[0] = False
        return grown

    def _late_rows(self, plan: Plan, working: np.ndarray) -> np.ndarray:
        """Rows outside the working set that are not strictly inactive in the exact problem."""
        late = (plan.residual <= ACTIVE_MARGIN) & ~working
        late[0] = False                                      # i = 0 involves no input
        return late

    def _converged(self, rows, active: np.ndarray, turn: np.ndarray) -> bool:
        """Is the new plan a KKT point of the exact problem?

        The subproblem differs from the exact problem only in the working rows'
        left side ||p(k+i+1) - c_j||, linearized along the unit vector n, and in
        the rows left out, which are strictly inactive.  Inactive cones carry no
        multiplier.  If the direction from c_j to every active cone's position
        has turned by less than the tolerance from n, the linearization is exact
        there in value and gradient, and the subproblem's KKT conditions are the
        exact problem's.  Without active cones the plan is the relaxed optimum.
        """
        if not len(rows):
            return True
        return not active.any() or bool(np.max(np.abs(turn[active])) <= self.tolerance)

    def _next_working_set(self, plan: Plan) -> None:
        """The next step starts from this plan and with its rows close to active, one step earlier.

        The last horizon step's rows are kept there too, as the last input is repeated.
        """
        self._previous_U = plan.U
        self._working = shifted(plan.residual <= WORKING_MARGIN)
