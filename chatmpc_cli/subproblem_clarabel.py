"""The convexified subproblem handed to Clarabel directly, in sparse (multiple-shooting) form.

The decision is z = [U; X; s]: the inputs u(k..k+N-1), the predicted states
x(k+1..k+N) and, when softened, one slack per barrier row.  Clarabel solves

    min 1/2 z' P z + q' z   s.t.  A z + s_K = b,  s_K in K,

and here

    cost      P, q: the diagonal weights Q, R, P of J on X and U (+ the L1 penalty on s),
    dynamics  x(k+1) - B u(k) = A x(k),  x(k+i+1) - A x(k+i) - B u(k+i) = 0      (zero cone),
    box       u <= u_max, -u <= u_max, -s <= 0                                   (non-negative cone),
    barrier   (n' (p(k+i+1) - c_j) + s_r,  sqrt(gamma_j) R_j,  sqrt(1 - gamma_j) (p(k+i) - c_j))
              in the second-order cone of dimension 4, one per row (see subproblem.py).

Each barrier row touches four entries of A, so the KKT system Clarabel factors
stays sparse however many rows and steps there are.  The sparsity pattern
depends only on the rows' horizon steps (and on softening): a Clarabel solver is
set up once per pattern and kept; later solves with the same pattern only
update the values of A, b and q.  No modelling layer is involved.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from .prediction import Prediction
from .subproblem import CLARABEL_TOLERANCES, BarrierRows

KEPT_PATTERNS = 32          # solvers kept, most recently used first


@dataclass
class _Pattern:
    """One sparsity pattern: its Clarabel solver and where the barrier rows' values go."""

    solver: object
    row_slots: np.ndarray    # positions of the cones' entries in A's CSC data
    b_slots: np.ndarray      # positions in b of the dynamics' right side and the cones' entries


class ClarabelSubproblem:
    """Assemble the subproblem for Clarabel and solve it, reusing one solver per pattern."""

    backend = "direct"

    def __init__(self, pred: Prediction):
        import clarabel

        self._clarabel = clarabel
        self.pred = pred
        N = self.N = pred.N
        self.n = 6 * N                                          # [U; X] without slack
        self.settings = {}
        for soft in (False, True):
            settings = self.settings[soft] = clarabel.DefaultSettings()
            settings.verbose = False
            settings.presolve_enable = False                    # keeps the data updatable
            # no equilibration: its scaling is computed from the data a solver is set up
            # with and kept through updates, so an answer would depend on which problem
            # set the solver up (an earlier step, an earlier episode); these data are
            # well scaled, and Clarabel takes as many iterations without it
            settings.equilibrate_enable = False
            # refinement doubles the time of these small, well-scaled systems; the
            # softened problem keeps it, since its slack must be accurate
            settings.iterative_refinement_enable = soft
            for name, value in CLARABEL_TOLERANCES.items():
                setattr(settings, name, value)
        self._patterns: dict[tuple, _Pattern] = {}
        self._cost_matrices: dict[int, object] = {}
        self._fixed_entries()
        weights = np.concatenate([np.tile(pred.R, N), pred.state_weights().reshape(-1)])
        self.P_diag = 2.0 * weights
        self.q_fixed = np.concatenate([np.zeros(2 * N), -2.0 * (pred.state_weights() * pred.x_goal).reshape(-1)])

    # ------------------------------------------------------------------ data
    def _input(self, i):
        """First column of u(k+i), i = 0..N-1."""
        return 2 * i

    def _state(self, i):
        """First column of x(k+i) = [p; v], i = 1..N: its position comes first."""
        return 2 * self.N + 4 * (i - 1)

    def _fixed_entries(self) -> None:
        """Entries of A for the dynamics and the box, which never change."""
        N, A, B = self.N, self.pred.A, self.pred.B
        rows, cols, vals = [], [], []

        def block(r0, c0, M, sign=1.0):
            r, c = np.nonzero(M)
            rows.extend(r0 + r), cols.extend(c0 + c), vals.extend(sign * M[r, c])

        for i in range(N):                                      # x(k+i+1) - A x(k+i) - B u(k+i) = 0
            block(4 * i, self._state(i + 1), np.eye(4))
            block(4 * i, self._input(i), B, -1.0)
            if i:
                block(4 * i, self._state(i), A, -1.0)
        block(4 * N, 0, np.eye(2 * N))                          # u <= u_max
        block(6 * N, 0, np.eye(2 * N), -1.0)                    # -u <= u_max
        self.fixed = (np.array(rows), np.array(cols), np.array(vals, float))
        self.b_box = np.full(4 * N, self.pred.u_max)

    def _row_pattern(self, rows: BarrierRows, soft: bool, first_row: int):
        """Rows and columns of the barrier cones' entries in A, in the order of _row_values:
        four per row, then the slacks of the softened rows."""
        steps = rows.step
        r0 = first_row + 4 * np.arange(len(steps))
        p_next, p_now = self._state(steps + 1), self._state(steps)
        r = np.stack([r0, r0, r0 + 2, r0 + 3], 1).ravel()
        c = np.stack([p_next, p_next + 1, p_now, p_now + 1], 1).ravel()
        if soft:
            slack_rows = r0[rows.softened()]
            r = np.concatenate([r, slack_rows])
            c = np.concatenate([c, self.n + np.arange(len(slack_rows))])
        return r, c

    @staticmethod
    def _row_values(rows: BarrierRows, soft: bool):
        """Values of the cones' entries of A (-n', -sqrt(1 - gamma) I, -1 on the slack) and of b."""
        root = rows.sqrt_one_minus_gamma
        values = np.stack([-rows.normal[:, 0], -rows.normal[:, 1], -root, -root], 1).ravel()
        if soft:
            values = np.concatenate([values, -np.ones(int(rows.softened().sum()))])
        b = np.empty((len(root), 4))
        b[:, 0] = -np.einsum("rd,rd->r", rows.normal, rows.center)
        b[:, 1] = rows.radius_term
        b[:, 2:] = -root[:, None] * rows.center
        return values, b.ravel()

    def _cones(self, C: int, slacks: int) -> list:
        clarabel, N = self._clarabel, self.N
        cones = [clarabel.ZeroConeT(4 * N), clarabel.NonnegativeConeT(4 * N + slacks)]
        return cones + [clarabel.SecondOrderConeT(4)] * C

    def forget(self) -> None:
        """Drop the kept solvers (each keeps data from its last solve)."""
        self._patterns.clear()

    # ---------------------------------------------------------------- solving
    def solve(self, x: np.ndarray, rows: BarrierRows, soft: bool = False, fresh: bool = False):
        """(U (N, 2), the softened rows' slacks or None), or None when Clarabel finds no solution."""
        key = (soft, rows.step.tobytes(), rows.penalty.tobytes() if soft and rows.penalty is not None else b"")
        pattern = None if fresh else self._patterns.pop(key, None)
        values, b_rows = self._row_values(rows, soft)
        b_dynamics = self.pred.A @ x                             # x(k+1) - B u(k) = A x(k)
        if pattern is None:
            pattern = self._setup(rows, soft, values, b_rows, b_dynamics)
        else:
            pattern.solver.update(A=(pattern.row_slots, values),
                                  b=(pattern.b_slots, np.concatenate([b_dynamics, b_rows])))
        self._patterns[key] = pattern                            # most recent last
        if len(self._patterns) > KEPT_PATTERNS:
            self._patterns.pop(next(iter(self._patterns)))
        solution = pattern.solver.solve()
        if str(solution.status) not in ("Solved", "AlmostSolved"):
            return None
        z = np.asarray(solution.x)
        return z[: 2 * self.N].reshape(self.N, 2), (z[self.n :] if soft else None)

    def _setup(self, rows: BarrierRows, soft: bool, values, b_rows, b_dynamics) -> "_Pattern":
        """A Clarabel solver for this pattern, and where the barrier rows' values go in its data.

        A is assembled in CSC form directly (entries sorted by column, then row):
        scipy's conversions from triplets cost more than Clarabel's own setup.
        """
        N, C = self.N, len(rows)
        extra = int(rows.softened().sum()) if soft else 0       # one slack per softened row
        n = self.n + extra
        fr, fc, fv = self.fixed
        rr, rc = self._row_pattern(rows, soft, 8 * N + extra)
        if soft:                                                 # -s <= 0
            fr = np.concatenate([fr, 8 * N + np.arange(extra)])
            fc = np.concatenate([fc, self.n + np.arange(extra)])
            fv = np.concatenate([fv, -np.ones(extra)])
        r, c = np.concatenate([fr, rr]), np.concatenate([fc, rc])
        m = 8 * N + extra + 4 * C
        order = np.argsort(c * m + r, kind="stable")             # CSC entry k holds assembly entry order[k]
        indptr = np.zeros(n + 1, dtype=np.int64)
        np.cumsum(np.bincount(c, minlength=n), out=indptr[1:])
        A = sp.csc_matrix((np.concatenate([fv, values])[order], r[order], indptr), shape=(m, n))
        slots = np.empty(len(order), int)
        slots[order] = np.arange(len(order))
        b = np.concatenate([np.zeros(4 * N), self.b_box, np.zeros(extra), b_rows])
        b[:4] = b_dynamics
        q = np.concatenate([self.q_fixed, rows.slack_penalty() if soft else np.zeros(0)])
        solver = self._clarabel.DefaultSolver(self._cost_matrix(extra), q, A, b, self._cones(C, extra),
                                              self.settings[soft])
        b_slots = np.concatenate([np.arange(4), 8 * N + extra + np.arange(4 * C)])
        return _Pattern(solver, slots[len(fv):], b_slots)

    def _cost_matrix(self, extra: int):
        """P: the diagonal weights on [U; X], nothing on the slacks (one matrix per slack count)."""
        if extra not in self._cost_matrices:
            n = self.n
            indptr = np.concatenate([np.arange(n + 1), np.full(extra, n)])
            self._cost_matrices[extra] = sp.csc_matrix((self.P_diag, np.arange(n), indptr), shape=(n + extra,) * 2)
        return self._cost_matrices[extra]

    def check(self, x: np.ndarray) -> None:
        """Solve the relaxed problem at x twice, set up and then updated: the data must be finite,
        Clarabel's interface what this module uses, and the answer a plan in the box."""
        if not self.pred.finite:
            raise ValueError(f"the predicted states overflow with dt = {self.pred.A[0, 2]:g} over "
                             f"{self.N} steps")
        for _ in range(2):
            out = self.solve(x, BarrierRows.none())
            if out is None:
                raise ValueError("Clarabel found no solution of the problem without barrier rows")
            if np.max(np.abs(out[0])) > self.pred.u_max * (1 + 1e-6):
                raise ValueError("Clarabel's solution leaves the input box")
