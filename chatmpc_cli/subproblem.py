"""The convexified MPC-CBF subproblem, whatever solves it.

The barrier row of obstacle j at horizon step i,

    h_j(p(k+i+1)) >= (1 - gamma_j) h_j(p(k+i)),    h_j(p) = ||p - c_j||^2 - R_j^2,

is, both sides being non-negative, the same as

    ||p(k+i+1) - c_j||  >=  || (sqrt(gamma_j) R_j,  sqrt(1 - gamma_j) (p(k+i) - c_j)) ||.

The right side is convex.  The left side is convex too, so it is replaced by its
linearization around a point p_bar of the previous plan, n' (p(k+i+1) - c_j)
with n the unit vector from c_j towards p_bar: a lower bound, so the row

    n' (p(k+i+1) - c_j)  >=  || (sqrt(gamma_j) R_j,  sqrt(1 - gamma_j) (p(k+i) - c_j)) ||

is a second-order cone inside the true constraint, whatever p_bar is.  Every
solution of the subproblem is therefore safe; at a fixed point (p_bar = p) the
cone's gradient is the true row's, so the plan is a KKT point of the exact
problem.  Softened, the left side gets a slack under an exact L1 penalty.

A softened row gives way in its rate before its margin: beside each softened
row goes its margin row, the same row at gamma_j = 1,

    n' (p(k+i+1) - c_j)  >=  R_j            (h_j(p(k+i+1)) >= 0, linearized),

hard where the subproblem allows it, else with a slack that costs
MARGIN_PENALTY, thirty times a rate's.  Where no plan keeps the rate
(h_j(k+i+1) >= (1 - gamma_j) h_j(k+i)), the one chosen stays out of the margin
whenever the subproblem can, and enters it as little as it can otherwise.

Rows with i = 0 involve no input (p(k+1) = p(k) + dt v(k)): they are checked,
not modelled.  A solver takes the measured state and the rows and returns the
inputs U (N, 2) and the slack per row (or None when it has no solution).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SLACK_PENALTY = 1e5      # exact L1 penalty on the softened rows' slack (cost per metre)
# the same on a margin row's slack: at 1e6 one of ten softened episodes of a study still
# entered a margin, from 3e7 on Clarabel stops short of its accuracy (the plain softening then)
MARGIN_PENALTY = 3e6
# Clarabel's default 1e-8 on the duality gap leaves the inputs off by up to 1e-4
# on flat steps near the goal; 1e-10 gives about 1e-7.  A solve that stops short
# of it ("almost solved") must still have reached Clarabel's default accuracy.
CLARABEL_TOLERANCES = {
    "tol_gap_abs": 1e-10, "tol_gap_rel": 1e-10, "tol_feas": 1e-10, "tol_ktratio": 1e-8,
    "reduced_tol_gap_abs": 1e-8, "reduced_tol_gap_rel": 1e-8, "reduced_tol_feas": 1e-8,
    "reduced_tol_ktratio": 1e-6,
}


@dataclass(frozen=True)
class BarrierRows:
    """Working rows (i, j), each linearized as a second-order cone."""

    step: np.ndarray                  # i in 1..N-1: the row couples p(k+i) and p(k+i+1)
    obstacle: np.ndarray              # j
    normal: np.ndarray                # n, unit, (C, 2)
    center: np.ndarray                # c_j, (C, 2)
    radius_term: np.ndarray           # sqrt(gamma_j) R_j, (C,)
    sqrt_one_minus_gamma: np.ndarray  # sqrt(1 - gamma_j), (C,)
    penalty: np.ndarray | None = None # cost per metre of each row's slack when softened, inf: no
                                      # slack (C,); None: SLACK_PENALTY for every row

    def __len__(self) -> int:
        return len(self.step)

    def softened(self) -> np.ndarray:
        """Which rows get a slack when the subproblem is softened."""
        return np.ones(len(self.step), bool) if self.penalty is None else np.isfinite(self.penalty)

    def slack_penalty(self) -> np.ndarray:
        """The cost per metre of the softened rows' slacks, in row order."""
        if self.penalty is None:
            return np.full(len(self.step), SLACK_PENALTY)
        return self.penalty[np.isfinite(self.penalty)]

    @classmethod
    def none(cls) -> "BarrierRows":
        """No rows: the relaxed problem."""
        empty = np.zeros(0)
        return cls(np.zeros(0, int), np.zeros(0, int), np.zeros((0, 2)), np.zeros((0, 2)), empty, empty)


class Geometry:
    """Obstacles and per-step barrier rates: h, the exact residuals, the linearized rows."""

    def __init__(self, centers: np.ndarray, margins: np.ndarray, gamma: np.ndarray, p0: np.ndarray):
        self.centers, self.margins, self.gamma = centers, margins, gamma
        self.one_minus_gamma = 1.0 - gamma
        self.sqrt_one_minus_gamma = np.sqrt(self.one_minus_gamma)
        self.radius_term = np.sqrt(gamma) * margins
        self.h0 = self.h(p0[None, :])[0]                      # h_j(p(k)), (J,)

    def h(self, P: np.ndarray) -> np.ndarray:
        """h_j at the positions P (N, 2): (N, J)."""
        diff = P[:, None, :] - self.centers
        return np.einsum("njd,njd->nj", diff, diff) - self.margins**2

    def residual(self, h_plan: np.ndarray) -> np.ndarray:
        """h_j(p(k+i+1)) - (1 - gamma_j) h_j(p(k+i)) for i = 0..N-1, (N, J), units of h."""
        out = h_plan.copy()
        out[0] -= self.one_minus_gamma * self.h0
        out[1:] -= self.one_minus_gamma * h_plan[:-1]
        return out

    def angles(self, ri: np.ndarray, rj: np.ndarray, P: np.ndarray) -> np.ndarray:
        """Direction of p(k+i+1) (P[i]) seen from c_j for rows (ri, rj), radians."""
        away = P[ri] - self.centers[rj]
        degenerate = np.hypot(away[:, 0], away[:, 1]) < 1e-9      # the plan passes through a centre:
        if degenerate.any():                                       # face its previous position instead
            away[degenerate] = P[ri[degenerate] - 1] - self.centers[rj[degenerate]] + 1e-6
        return np.arctan2(away[:, 1], away[:, 0])

    def rows(self, ri: np.ndarray, rj: np.ndarray, angle: np.ndarray) -> BarrierRows:
        """Rows (ri, rj), i >= 1, linearized along the unit vectors n at the given angles."""
        return BarrierRows(
            step=ri,
            obstacle=rj,
            normal=np.stack([np.cos(angle), np.sin(angle)], axis=1),
            center=self.centers[rj],
            radius_term=self.radius_term[rj],
            sqrt_one_minus_gamma=self.sqrt_one_minus_gamma[rj],
        )

    def with_margin_rows(self, rows: BarrierRows, penalty: float) -> BarrierRows:
        """The rows, then their margin rows (gamma_j = 1: h_j(p(k+i+1)) >= 0) at this slack penalty."""
        C = len(rows)
        return BarrierRows(
            step=np.concatenate([rows.step, rows.step]),
            obstacle=np.concatenate([rows.obstacle, rows.obstacle]),
            normal=np.concatenate([rows.normal, rows.normal]),
            center=np.concatenate([rows.center, rows.center]),
            radius_term=np.concatenate([rows.radius_term, self.margins[rows.obstacle]]),
            sqrt_one_minus_gamma=np.concatenate([rows.sqrt_one_minus_gamma, np.zeros(C)]),
            penalty=np.concatenate([np.full(C, SLACK_PENALTY), np.full(C, penalty)]),
        )

    def cone_residual(self, rows: BarrierRows, P: np.ndarray) -> np.ndarray:
        """n' (p(k+i+1) - c_j) - ||(sqrt(gamma_j) R_j, sqrt(1 - gamma_j) (p(k+i) - c_j))|| at P, metres."""
        now = rows.sqrt_one_minus_gamma[:, None] * (P[rows.step - 1] - rows.center)
        left = np.einsum("rd,rd->r", rows.normal, P[rows.step] - rows.center)
        return left - np.sqrt(rows.radius_term**2 + np.einsum("rd,rd->r", now, now))


def wrap(angle: np.ndarray) -> np.ndarray:
    """Angles in [-pi, pi)."""
    return (angle + np.pi) % (2 * np.pi) - np.pi


class Anderson:
    """Anderson acceleration of the fixed-point iteration: linearization angles -> the plan's angles.

    Any angle gives a safe subproblem (its cones lie inside the true rows), so
    the next linearization may be extrapolated from the last few iterates; the
    fixed point, and with it the KKT point, is the same.  Restarts whenever the
    residual grows.
    """

    def __init__(self, memory: int = 3):
        self.memory = memory
        self.images: list[np.ndarray] = []
        self.residuals: list[np.ndarray] = []

    def next(self, angle: np.ndarray, image: np.ndarray) -> np.ndarray:
        residual = image - angle
        if self.residuals and np.max(np.abs(residual)) > np.max(np.abs(self.residuals[-1])):
            self.images, self.residuals = [], []
        self.images = (self.images + [image])[-self.memory - 1 :]
        self.residuals = (self.residuals + [residual])[-self.memory - 1 :]
        if len(self.residuals) < 2:
            return image
        dF = np.diff(np.array(self.residuals), axis=0).T                # (C, m)
        dG = np.diff(np.array(self.images), axis=0).T
        weights = np.linalg.lstsq(dF, residual, rcond=None)[0]
        return image - dG @ weights

