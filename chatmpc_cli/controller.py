"""The controller C_theta: MPC with discrete-time control barrier functions (MPC-CBF).

At each step the controller solves, from the measured state x(k),

    min  sum_{i=1..N} x~(k+i)' Q x~(k+i) + u(k+i-1)' R u(k+i-1)  +  x~(k+N)' P x~(k+N)
    s.t. x(k+i+1) = A x(k+i) + B u(k+i),   |u| <= u_max,
         h_j(x(k+i+1)) >= (1 - gamma_{m(j)}) h_j(x(k+i))     for every obstacle j, i = 0..N-1,

with h_j(x) = ||p - p_j||^2 - R_j^2 and x~ = x - [goal, 0, 0].  The barrier rows are
not convex: h_j(x(k+i+1)) is convex, so it is replaced by its linearization around
the previous iterate (a lower bound), while (1 - gamma) h_j(x(k+i)) is kept exact
as a convex quadratic.  Each subproblem is a second-order cone program whose
feasible set lies inside the true one, so every iterate is safe; iterating
(sequential convex programming) converges to a KKT point of the exact problem.

How a step is solved, fast (see the README's "Controller speed"):

- The subproblem is modelled in cvxpy with Parameters (DPP) in condensed form,
  the inputs being the only decision.  Barrier rows enter as parameter values,
  so one compiled model per row capacity serves any set of rows.  Solves do not
  go through cvxpy: its compiled parameter-to-data map is evaluated directly
  into a Clarabel solver built once (``_DirectClarabel``).
- Only a working set of rows is modelled: those active in the last plan,
  shifted by one step.  Every other row must come out strictly inactive in the
  exact problem, or it joins and the subproblem is solved again; with no rows
  at all this is the relaxed problem, whose optimum is then the exact one.
- Iterations stop once every active row's linearization gap ||p - p_bar||^2 is
  negligible: the plan is then a KKT point of the exact problem.
- When the hard subproblem has no solution, every row is softened with slack
  under an exact L1 penalty, so the controller still returns an input and
  reports the violation.  Rows with i = 0 involve no input (p(k+1) = p(k) +
  dt v(k)); they are checked, not modelled.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import cvxpy as cp
import numpy as np
import scipy.sparse as sp

from .environment import ConfigError, Environment
from .plant import matrices
from .theta import gamma_problem

SLACK_PENALTY = 1e5
# A barrier row counts as violated when its slack exceeds this, in units of h
# (m^2): well above the solver's feasibility accuracy on these data (about 1e-6),
# far below anything visible (1e-5 m^2 is about 1e-5 m of distance at R = 0.5).
VIOLATION_TOLERANCE = 1e-5
# A barrier row is taken as active when its residual is at most this (units of h).
ACTIVE_MARGIN = 1e-5
# SCP stops once every active row's linearization gap ||p - p_bar||^2 is below
# this (m^2): the plan is then a KKT point of the exact problem to about 1e-3 in u.
GAP_TOLERANCE = 1e-7
# Rows this close to active (units of h) start the next step's working set.
WORKING_MARGIN = 1e-3


@dataclass(frozen=True)
class StepResult:
    """One MPC step: the input to apply and what the solver saw."""

    u: np.ndarray            # u(k|k), shape (2,)
    U: np.ndarray            # u(k..k+N-1|k), shape (N, 2)
    X: np.ndarray            # x(k+1..k+N|k), shape (N, 4)
    cost: float              # J of the returned plan (without slack penalty)
    violation: float         # largest barrier shortfall, units of h (0 when the plan is safe)
    iterations: int          # SCP iterations
    seconds: float           # wall time of the whole step
    converged: bool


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
    """MPC-CBF solved by sequential convex programming; build once per environment."""

    def __init__(
        self,
        env: Environment,
        tolerance: float = 1e-4,
        max_iterations: int = 20,
        gap_tolerance: float | None = None,
        backend: str = "direct",
        models: dict | None = None,
    ):
        """``models``: compiled subproblems by capacity to share with other controllers of the
        same horizon, dt, weights, u_max and backend (a model holds no obstacle data: rows
        enter as parameter values), so that many environments compile them once."""
        if backend not in ("direct", "cvxpy"):
            raise ValueError(f"unknown backend {backend!r}")
        self.env = env
        cfg = env.controller
        self.N = N = cfg.horizon
        self.A, self.B = matrices(cfg.dt)
        self.u_max = cfg.u_max
        self.tolerance = tolerance
        self.gap_tolerance = GAP_TOLERANCE if gap_tolerance is None else gap_tolerance
        self.max_iterations = max_iterations
        self.backend = backend
        self.centers = np.array([o.position for o in env.obstacles])      # (J, 2)
        self.margins = np.array([o.margin for o in env.obstacles])        # (J,)
        self.x_goal = env.x_goal
        self.Qd = np.asarray(cfg.Q, float)
        self.Rd = np.asarray(cfg.R, float)
        self.Pd = np.asarray(cfg.P, float)
        J = len(self.centers)
        self.J = J
        self._prepare(N)
        # Working set: the subproblem carries only the barrier rows that were
        # active in the last plan (shifted by one step); every other row must
        # come out strictly inactive in the exact problem, or it joins and the
        # subproblem is solved again.  Rows enter as parameter values, so a
        # model depends only on how many rows it can hold: models are compiled
        # for capacities 1, 2, 4, ... when first needed (unused places hold a
        # row that is always satisfied), capacity 0 being the problem without
        # barrier rows.  The softened model (slack on every row) is the last
        # resort.  Rows with i = 0 involve no input (p(k+1) = p(k) + dt v(k)),
        # so they are checked, not modelled.
        self.M = (N - 1) * J                                             # cone rows i = 1..N-1
        self._models: dict[int, _Subproblem] = models if models is not None else {}
        self._soft: _Subproblem | None = None                           # compiled when first needed
        self._model(0)
        self._previous_U: np.ndarray | None = None
        self._working = np.zeros((N, J), bool)                           # rows (i, j); i = 0 unused

    # ------------------------------------------------------------------ model
    def _prepare(self, N: int) -> None:
        """Prediction matrices: x(k+1..k+N) = Phi x(k) + Gamma U, U = [u(k); ...; u(k+N-1)]."""
        A, B = self.A, self.B
        powers = [np.linalg.matrix_power(A, i) for i in range(N + 1)]
        Gamma = np.zeros((4 * N, 2 * N))
        for i in range(N):
            for l in range(i + 1):
                Gamma[4 * i : 4 * i + 4, 2 * l : 2 * l + 2] = powers[i - l] @ B
        self.Phi = np.vstack(powers[1:])                                    # (4N, 4)
        self.Gamma = Gamma
        W = np.kron(np.eye(N), np.diag(self.Qd))
        W[-4:, -4:] += np.diag(self.Pd)
        self.W = W
        H = Gamma.T @ W @ Gamma + np.kron(np.eye(N), np.diag(self.Rd))
        self.H = 0.5 * (H + H.T)
        # linear cost 2 Gamma' W (Phi x - x_goal) = L x + l0; free positions = Phi_p x
        linear_cost = 2.0 * Gamma.T @ W
        self._L = linear_cost @ self.Phi
        self._l0 = -linear_cost @ np.tile(self.x_goal, N)
        self._Phi_p = self.Phi.reshape(N, 4, 4)[:, :2, :]
        self._Gamma_p = Gamma.reshape(N, 4, 2 * N)[:, :2, :]           # d p(k+1+i) / dU

    def _build(self, capacity: int, soft: bool = False) -> "_Subproblem":
        """The convexified subproblem for up to ``capacity`` barrier rows (i >= 1).

        The inputs are the only decision (condensed form): predicted positions
        are p(k+1+i) = free_i + Gamma_p[i] U, with the free response free_i
        computed outside the model.  Row r, for obstacle j at horizon step i,
        reads

            ||Z_r U + zoff_r||^2  <=  G_r U + offset_r

        where G_r U + offset_r is the linearization of h_j(p(k+i+1)) around the
        previous iterate plus (1 - gamma) R^2, and Z_r U + zoff_r is
        sqrt(1 - gamma) (p(k+i) - p_j): the right side is a lower bound of the
        true term, the left side is exact, so the row is a second-order cone
        inside the true constraint.  G, offset, Z and zoff are parameters
        (products with U stay DPP), so the model fits any set of rows; places
        left unused hold 0 <= 1.  With ``soft`` every row gets a slack under an
        exact L1 penalty.  Capacity 0 is the problem without barrier rows.
        """
        N, C = self.N, capacity
        U = cp.Variable(2 * N, name="U")
        linear = cp.Parameter(2 * N, name="linear")          # 2 Gamma' W (Phi x - x_goal)
        constraints = [U <= self.u_max, U >= -self.u_max]
        objective = cp.quad_form(U, self.H, assume_PSD=True) + linear @ U
        parameters = {"linear": linear}
        slack = None
        if C:
            G = cp.Parameter((C, 2 * N), name="G")
            offset = cp.Parameter(C, name="offset")
            Z = cp.Parameter((2 * C, 2 * N), name="Z")
            zoff = cp.Parameter(2 * C, name="zoff")
            w = G @ U + offset
            if soft:
                slack = cp.Variable(C, name="slack")
                w = w + slack
                constraints.append(slack >= 0)
                objective = objective + SLACK_PENALTY * cp.sum(slack)
            z = cp.reshape(Z @ U + zoff, (2, C), order="F")
            constraints.append(
                cp.SOC(w + 1, cp.vstack([2 * z, cp.reshape(w - 1, (1, C), order="F")]), axis=0)
            )
            parameters.update(G=G, offset=offset, Z=Z, zoff=zoff)
        problem = cp.Problem(cp.Minimize(objective), constraints)
        assert problem.is_dcp(dpp=True)
        return _Subproblem(problem, U, slack, parameters, direct=self.backend == "direct")

    def _soft_model(self) -> "_Subproblem":
        if self._soft is None:
            self._soft = self._build(self.M, soft=True)
            if self._soft.direct is not None:      # rarely used, and its slack must be accurate
                self._soft.direct.settings.iterative_refinement_enable = True
        return self._soft

    def _capacity(self, rows: int) -> int:
        capacity = 1
        while capacity < rows:
            capacity *= 2
        return min(capacity, self.M) if rows else 0

    def _model(self, capacity: int) -> "_Subproblem":
        if capacity not in self._models:
            self._models[capacity] = self._build(capacity)
        return self._models[capacity]

    # --------------------------------------------------------------- solving
    def reset(self, solvers: bool = False) -> None:
        """Forget the warm start (call between episodes).  With ``solvers`` also drop the
        Clarabel solvers, which keep data from earlier solves: the next episode is then
        bitwise the same whatever ran before it (a study's users, on any worker)."""
        self._previous_U = None
        self._working = np.zeros((self.N, self.J), bool)
        if solvers:
            for model in [*self._models.values(), self._soft]:
                if model is not None and model.direct is not None:
                    model.direct.solver = None

    def predict(self, x: np.ndarray, U: np.ndarray) -> np.ndarray:
        """Predicted states x(k+1..k+N) (N, 4) under inputs U (N, 2)."""
        return (self.Phi @ x + self.Gamma @ U.reshape(-1)).reshape(self.N, 4)

    def plan_cost(self, X: np.ndarray, U: np.ndarray) -> float:
        err = X - self.x_goal
        return float(
            np.sum(err * err * self.Qd) + np.sum(U * U * self.Rd) + np.sum(err[-1] ** 2 * self.Pd)
        )

    def _step_data(self, x: np.ndarray, gamma: np.ndarray) -> "_StepData":
        """What stays fixed over the SCP iterations of one step."""
        keep = 1.0 - gamma                                       # (J,)
        d0 = x[:2] - self.centers
        return _StepData(
            x=x,
            keep=keep,
            root=np.sqrt(keep),
            free=self._Phi_p @ x,                                # free response of p(k+1..k+N), (N, 2)
            h0=np.einsum("jd,jd->j", d0, d0) - self.margins**2,
            linear=self._L @ x + self._l0,
        )

    def _geometry(self, P: np.ndarray):
        """h_j and its gradient at predicted positions P (N, 2): (N, J) and (N, J, 2)."""
        diff = P[:, None, :] - self.centers
        return np.einsum("njd,njd->nj", diff, diff) - self.margins**2, 2.0 * diff

    def _row_values(self, data: "_StepData", ri, rj, P_bar, h_bar, g, capacity: int) -> dict:
        """Parameters of the row model for rows (ri, rj), linearized around P_bar."""
        n, N = len(ri), self.N
        G = np.zeros((capacity, 2 * N))
        offset = np.ones(capacity)                               # unused places: 0 <= 1
        Z = np.zeros((capacity, 2, 2 * N))
        zoff = np.zeros((capacity, 2))
        if n:
            gr = g[ri, rj]                                       # gradient of h at p_bar(k+i+1)
            G[:n] = np.einsum("rd,rdk->rk", gr, self._Gamma_p[ri])
            offset[:n] = (
                h_bar[ri, rj]
                + np.einsum("rd,rd->r", gr, data.free[ri] - P_bar[ri])
                + data.keep[rj] * self.margins[rj] ** 2
            )
            root = data.root[rj]
            Z[:n] = root[:, None, None] * self._Gamma_p[ri - 1]
            zoff[:n] = root[:, None] * (data.free[ri - 1] - self.centers[rj])
        return {
            "linear": data.linear,
            "G": G.ravel(order="F"),
            "offset": offset,
            "Z": Z.reshape(2 * capacity, 2 * N).ravel(order="F"),
            "zoff": zoff.reshape(-1),
        }

    def _solve_subproblem(self, data, working, P_bar, h_bar, g):
        """Inputs (N, 2), barrier slack (N, J) or None, and the working rows used.

        The working rows' hard subproblem first; when it has no solution (then
        neither has the one with every row), the softened one with every row.
        """
        ri, rj = np.nonzero(working)
        capacity = self._capacity(len(ri))
        model = self._model(capacity)
        if capacity == 0:
            U = model.solve({"linear": data.linear})
        else:
            U = model.solve(self._row_values(data, ri, rj, P_bar, h_bar, g, capacity))
        if U is not None:
            return U.reshape(self.N, 2), None, working
        everything = np.ones((self.N, self.J), bool)
        everything[0] = False
        if not self.M:
            return None, None, everything
        soft = self._soft_model()
        ri, rj = np.nonzero(everything)
        values = self._row_values(data, ri, rj, P_bar, h_bar, g, self.M)
        solution = soft.solve(values)
        if solution is None and soft.direct is not None:
            solution = soft.solve(values, fresh=True)            # a solver built anew from the data
        if solution is None:
            return None, None, everything
        U, row_slack = solution
        slack = np.zeros((self.N, self.J))
        slack[ri, rj] = np.maximum(row_slack, 0.0)
        return U.reshape(self.N, 2), slack, everything

    def _barrier_residual(self, data: "_StepData", h_next, h_new):
        """Rows' h(p(k+i+1)) (as given) minus (1 - gamma) h(p(k+i)), (N, J)."""
        out = h_next.copy()
        out[0] -= data.keep * data.h0
        out[1:] -= data.keep * h_new[:-1]
        return out

    def _tight(self, data, working, P_bar, h_bar, g, P_new, h_new, slack) -> bool:
        """Is the new plan a KKT point of the exact problem already?

        The subproblem differs from the exact problem only in the working rows'
        next-position term, linearized at P_bar, and in the rows left out, which
        the caller has checked to be strictly inactive.  Rows inactive at the
        solution carry no multiplier, so if every active row's next position
        stayed at its linearization point (the linearization of h is exact up
        to ||p - p_bar||^2), the subproblem's KKT conditions are the exact
        problem's, and one more iteration would return the same plan.
        """
        ri, rj = np.nonzero(working)
        if not len(ri):
            return True
        step = P_new - P_bar
        residual = (
            h_bar[ri, rj]
            + np.einsum("rd,rd->r", g[ri, rj], step[ri])         # linearized h(p(k+i+1))
            - data.keep[rj] * h_new[ri - 1, rj]
        )
        if slack is not None:
            residual = residual + slack[ri, rj]
        active = residual <= ACTIVE_MARGIN
        if not active.any():
            return True
        gap = np.einsum("rd,rd->r", step[ri], step[ri])
        return bool(np.max(gap[active]) <= self.gap_tolerance)

    def step(self, x: np.ndarray, gamma: np.ndarray, U_init: np.ndarray | None = None) -> StepResult:
        """One MPC step from measured state x with per-obstacle barrier rates gamma."""
        t0 = time.perf_counter()
        x = np.asarray(x, dtype=float)
        gamma = np.asarray(gamma, dtype=float)
        data = self._step_data(x, gamma)
        if U_init is None:
            if self._previous_U is None:
                U_init = np.zeros((self.N, 2))
            else:
                U_init = np.empty_like(self._previous_U)       # shifted, last input repeated
                U_init[:-1] = self._previous_U[1:]
                U_init[-1] = self._previous_U[-1]
        U_bar = np.clip(np.asarray(U_init, float), -self.u_max, self.u_max)
        X_bar = self.predict(x, U_bar)
        P_bar = X_bar[:, :2]
        h_bar, g = self._geometry(P_bar)
        working = self._working.copy()
        slack, exact = None, None
        converged, iterations, failed, late_rounds = False, 0, False, 0
        while iterations < self.max_iterations:
            iterations += 1
            U_new, slack, working = self._solve_subproblem(data, working, P_bar, h_bar, g)
            if U_new is None:
                # no solver answer at all (numerical failure): keep the last plan,
                # which the previous step found safe, and report the step as violated
                failed = True
                break
            X_new = self.predict(x, U_new)
            P_new = X_new[:, :2]
            h_new, g_new = self._geometry(P_new)
            exact = self._barrier_residual(data, h_new, h_new)
            # rows left out must be strictly inactive in the exact problem
            late = (exact <= ACTIVE_MARGIN) & ~working
            late[0] = False
            if late.any():
                late_rounds += 1
                working = working | late if late_rounds < 3 else np.ones_like(working)
                working[0] = False
                continue                                         # again, from the same P_bar
            # without barrier rows the plan is the relaxed optimum: it satisfies
            # every exact row, so it is the exact optimum
            done = (
                not working.any()
                or float(np.max(np.abs(U_new - U_bar))) <= self.tolerance
                or self._tight(data, working, P_bar, h_bar, g, P_new, h_new, slack)
            )
            U_bar, X_bar, P_bar, h_bar, g = U_new, X_new, P_new, h_new, g_new
            if done:
                converged = True
                break
        self._previous_U = U_bar
        violation = np.inf if failed else (0.0 if slack is None else float(np.max(slack)))
        if exact is not None:
            # rows i = 0 hold no input: a violated one is reported, not modelled
            violation = max(violation, float(-np.min(exact[0])))
            # next step starts with the rows active now, one step earlier
            active = exact <= WORKING_MARGIN
            nxt = np.zeros_like(self._working)
            nxt[1:-1] = active[2:]
            nxt[-1] |= active[-1]
            self._working = nxt
        return StepResult(
            u=U_bar[0].copy(),
            U=U_bar,
            X=X_bar,
            cost=self.plan_cost(X_bar, U_bar),
            violation=max(violation, 0.0),
            iterations=iterations,
            seconds=time.perf_counter() - t0,
            converged=converged,
        )


@dataclass(frozen=True)
class _StepData:
    x: np.ndarray
    keep: np.ndarray       # 1 - gamma, per obstacle
    root: np.ndarray       # sqrt(1 - gamma), per obstacle
    free: np.ndarray       # free response of the positions, (N, 2)
    h0: np.ndarray         # h_j at the measured position
    linear: np.ndarray     # linear cost term


class _Subproblem:
    """One cvxpy model of the subproblem and the way it is solved."""

    def __init__(self, problem, U, slack, parameters, direct: bool):
        self.problem, self.U, self.slack, self.parameters = problem, U, slack, parameters
        variables = (U,) if slack is None else (U, slack)
        self.direct = _DirectClarabel(problem, parameters, *variables) if direct else None

    def solve(self, values: dict, fresh: bool = False):
        """U (and slack, when softened), or None when there is no solution."""
        if self.direct is not None:
            out = self.direct.solve(values, fresh=fresh)
            if out is None:
                return None
            return out[0] if self.slack is None else out
        for name, value in values.items():
            param = self.parameters[name]
            param.value = np.reshape(value, param.shape, order="F")
        try:
            self.problem.solve(solver=cp.CLARABEL)
        except cp.error.SolverError:
            return None
        if self.problem.status not in (cp.OPTIMAL, cp.OPTIMAL_INACCURATE) or self.U.value is None:
            return None
        return self.U.value if self.slack is None else (self.U.value, self.slack.value)


class _DirectClarabel:
    """Solve a DPP cvxpy problem by evaluating its compiled data and calling Clarabel.

    cvxpy compiles the parametrized problem once into affine maps from the
    parameter vector to the values of the constraint matrix, the right-hand side
    and the linear cost, with a fixed sparsity pattern.  Each solve only
    multiplies those maps by the current parameter vector and updates a Clarabel
    solver built once: no canonicalization, matrix assembly or solver set-up in
    the loop.  The maps are checked once against cvxpy's own evaluation.
    """

    def __init__(self, problem: cp.Problem, parameters: dict, *variables: cp.Variable):
        import clarabel

        self._clarabel = clarabel
        data, _, _ = problem.get_problem_data(cp.CLARABEL)
        self.param_prob = pp = data[cp.settings.PARAM_PROB]
        self.cones = _clarabel_cones(clarabel, data["dims"])
        self.slices = []
        for var in variables:
            col = pp.var_id_to_col[var.id]
            self.slices.append(slice(col, col + var.size))
        self.n = pp.x.size
        self.columns = [(pp.param_id_to_col[p.id], p.size, name) for name, p in parameters.items()]
        self.vec = np.zeros(pp.total_param_size + 1)
        self.vec[pp.param_id_to_col[_constant_id()]] = 1.0
        self._compile_maps()
        self._check_maps(parameters)
        self.settings = clarabel.DefaultSettings()
        self.settings.verbose = False
        self.settings.presolve_enable = False           # keeps the data updatable
        self.settings.iterative_refinement_enable = False   # small, well-scaled KKT systems
        self.solver = None

    def _compile_maps(self) -> None:
        """Split cvxpy's reduced tensors into maps for the values of A, b and q."""
        pp = self.param_prob
        reduced = pp.reduced_A
        reduced.cache()
        indices, indptr, shape = reduced.problem_data_index
        n = self.n
        end_a = indptr[n]
        tensor = sp.csr_matrix(reduced.reduced_mat)
        self.A_map = -tensor[:end_a]                 # Clarabel wants A x + s = b, s in K
        self.b_map = tensor[end_a:]
        self.b_rows = np.asarray(indices[end_a:])
        self.m = shape[0]
        pattern = sp.csc_matrix(
            (np.arange(end_a, dtype=float), np.asarray(indices[:end_a]), np.asarray(indptr[: n + 1])),
            shape=(shape[0], n),
        )
        pattern.sort_indices()
        self.order = pattern.data.astype(int)        # cvxpy's entry order -> sorted CSC order
        self.A_indices, self.A_indptr = pattern.indices, pattern.indptr
        self.q_map = sp.csr_matrix(pp.q)[:n]
        P, *_ = pp.apply_parameters(quad_obj=True)
        self.P = sp.triu(P, format="csc")
        # one matrix for all three, rows of A already in sorted CSC order
        self.data_map = sp.vstack([self.A_map[self.order], self.b_map, self.q_map], format="csr")
        n_a, n_b = len(self.order), self.b_map.shape[0]
        self.A_part = slice(0, n_a)
        self.b_part = slice(n_a, n_a + n_b)
        self.q_part = slice(n_a + n_b, n_a + n_b + self.q_map.shape[0])
        self.b_template = np.zeros(self.m)

    def _check_maps(self, parameters: dict) -> None:
        """Evaluate both ways at random parameter values; they must agree."""
        rng = np.random.default_rng(0)
        values = {name: rng.uniform(0.1, 1.0, p.shape) for name, p in parameters.items()}
        for name, p in parameters.items():
            p.value = values[name]
        P, q, _, A, b = self.param_prob.apply_parameters(quad_obj=True, keep_zeros=True)
        A_mine, b_mine, q_mine = self._data({k: np.ravel(v, order="F") for k, v in values.items()})
        A_mine = sp.csc_matrix((A_mine, self.A_indices, self.A_indptr), shape=(self.m, self.n))
        ok = (
            abs(A_mine + A).max() < 1e-9
            and np.allclose(b_mine, b, atol=1e-9)
            and np.allclose(q_mine, q, atol=1e-9)
            and abs(sp.triu(P, format="csc") - self.P).max() < 1e-12
        )
        if not ok:
            raise RuntimeError("compiled problem data do not match cvxpy's evaluation")

    def _data(self, values: dict):
        vec = self.vec
        for col, size, name in self.columns:
            vec[col : col + size] = values[name]
        out = self.data_map @ vec
        b = self.b_template.copy()
        b[self.b_rows] = out[self.b_part]
        return out[self.A_part], b, out[self.q_part]

    def solve(self, values: dict, fresh: bool = False):
        A_values, b, q = self._data(values)
        if self.solver is None or fresh:
            A = sp.csc_matrix((A_values, self.A_indices, self.A_indptr), shape=(self.m, self.n))
            self.solver = self._clarabel.DefaultSolver(self.P, q, A, b, self.cones, self.settings)
        else:
            self.solver.update(q=q, A=A_values, b=b)
        sol = self.solver.solve()
        if str(sol.status) not in ("Solved", "AlmostSolved"):
            return None
        x = np.asarray(sol.x)
        return tuple(x[s] for s in self.slices)


def _constant_id():
    from cvxpy.lin_ops import lin_op

    return lin_op.CONSTANT_ID


def _clarabel_cones(clarabel, dims) -> list:
    cones = []
    if dims.zero:
        cones.append(clarabel.ZeroConeT(dims.zero))
    if dims.nonneg:
        cones.append(clarabel.NonnegativeConeT(dims.nonneg))
    for size in dims.soc:
        cones.append(clarabel.SecondOrderConeT(size))
    if dims.exp or dims.psd or dims.p3d:
        raise ValueError("unexpected cone types in the MPC subproblem")
    return cones
