"""The convexified subproblem as a cvxpy model, solved through cvxpy's own ``solve``.

This is the readable statement of the subproblem and the controller's fallback
when Clarabel cannot be driven directly (see ``subproblem_clarabel.py``).  It is
condensed: the inputs U are the only decision besides the slacks, positions
being p(k+1+i) = p_free(k+1+i) + S_p_u[i] U.  Row r of a model reads

    G_r U + offset_r (+ slack_r)  >=  || (radius_r, Z_r U + zoff_r) ||

with G_r U + offset_r = n' (p(k+i+1) - c_j), radius_r = sqrt(gamma_j) R_j and
Z_r U + zoff_r = sqrt(1 - gamma_j) (p(k+i) - c_j).  These are parameters
(DPP), so a model depends only on how many rows it holds: one is compiled per
capacity 1, 2, 4, ... when first needed, unused places holding 1 >= 0.
"""

from __future__ import annotations

import warnings

import numpy as np

from .prediction import Prediction
from .subproblem import CLARABEL_TOLERANCES, SLACK_PENALTY, BarrierRows

SLACK_CAP = 1e3     # metres: no bound for a softened row's slack in any room; 0 for a hard row


class CvxpySubproblem:
    """Condensed DPP models in cvxpy, one per row capacity and softening."""

    backend = "cvxpy"

    def __init__(self, pred: Prediction, max_rows: int):
        import cvxpy

        self.cp = cvxpy
        self.pred = pred
        self.N = pred.N
        self.max_rows = max_rows
        self.H, self.linear_map = pred.condensed_cost()
        self.S_p_u = pred.S_p_u
        self._models: dict[tuple[int, bool], tuple] = {}

    def _capacity(self, rows: int) -> int:
        capacity = 1
        while capacity < rows:
            capacity *= 2
        return min(capacity, max(self.max_rows, rows)) if rows else 0

    def _model(self, C: int, soft: bool):
        key = (C, soft and C > 0)
        if key not in self._models:
            self._models[key] = self._build(*key)
        return self._models[key]

    def _build(self, C: int, soft: bool):
        cp, N = self.cp, self.N
        U = cp.Variable(2 * N, name="U")
        linear = cp.Parameter(2 * N, name="linear")
        objective = cp.quad_form(U, self.H, assume_PSD=True) + linear @ U
        constraints = [U <= self.pred.u_max, U >= -self.pred.u_max]
        parameters, slack = {"linear": linear}, None
        if C:
            G, offset = cp.Parameter((C, 2 * N), name="G"), cp.Parameter(C, name="offset")
            radius = cp.Parameter(C, name="radius")
            Z, zoff = cp.Parameter((2 * C, 2 * N), name="Z"), cp.Parameter(2 * C, name="zoff")
            t = G @ U + offset
            if soft:
                slack = cp.Variable(C, name="slack")
                t = t + slack
                cap = parameters["cap"] = cp.Parameter(C, nonneg=True, name="cap")
                constraints += [slack >= 0, slack <= cap]             # cap 0: a hard row
                penalty = parameters["penalty"] = cp.Parameter(C, nonneg=True, name="penalty")
                objective = objective + penalty @ slack
            z = cp.reshape(Z @ U + zoff, (2, C), order="F")
            constraints.append(cp.SOC(t, cp.vstack([cp.reshape(radius, (1, C), order="F"), z]), axis=0))
            parameters.update(G=G, offset=offset, radius=radius, Z=Z, zoff=zoff)
        problem = cp.Problem(cp.Minimize(objective), constraints)
        return problem, U, slack, parameters

    def _values(self, x: np.ndarray, rows: BarrierRows, C: int) -> dict:
        n, N = len(rows), self.N
        free = self.pred.free_positions(x)
        G, offset, radius = np.zeros((C, 2 * N)), np.ones(C), np.zeros(C)
        cap, penalty = np.full(C, SLACK_CAP), np.full(C, SLACK_PENALTY)
        Z, zoff = np.zeros((C, 2, 2 * N)), np.zeros((C, 2))
        if n:
            i, root = rows.step, rows.sqrt_one_minus_gamma
            G[:n] = np.einsum("rd,rdk->rk", rows.normal, self.S_p_u[i])
            offset[:n] = np.einsum("rd,rd->r", rows.normal, free[i] - rows.center)
            radius[:n] = rows.radius_term
            Z[:n] = root[:, None, None] * self.S_p_u[i - 1]
            zoff[:n] = root[:, None] * (free[i - 1] - rows.center)
            cap[:n] = np.where(rows.softened(), SLACK_CAP, 0.0)
            if rows.penalty is not None:
                penalty[:n] = np.where(rows.softened(), rows.penalty, 0.0)
        return {"linear": self.linear_map @ np.append(x, 1.0), "G": G, "offset": offset, "radius": radius,
                "Z": Z.reshape(2 * C, 2 * N), "zoff": zoff.reshape(-1), "cap": cap,
                "penalty": penalty}

    def solve(self, x: np.ndarray, rows: BarrierRows, soft: bool = False, fresh: bool = False):
        """(U (N, 2), slack (C,) or None), or None when there is no solution."""
        cp = self.cp
        C = self._capacity(len(rows))
        try:
            problem, U, slack, parameters = self._model(C, soft)
            for name, value in self._values(x, rows, C).items():
                if name in parameters:
                    parameters[name].value = value
            with warnings.catch_warnings():               # "may be inaccurate": the status says it
                warnings.simplefilter("ignore", UserWarning)
                problem.solve(solver=cp.CLARABEL, **CLARABEL_TOLERANCES)
        except (cp.error.SolverError, ValueError, ArithmeticError):
            return None
        if problem.status not in (cp.OPTIMAL, cp.OPTIMAL_INACCURATE) or U.value is None:
            return None
        plan = np.asarray(U.value).reshape(self.N, 2)
        return plan, (np.asarray(slack.value)[: len(rows)] if slack is not None else None)
