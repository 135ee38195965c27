"""Newton's method on the exact problem's KKT conditions, for a guessed active set.

Condensed, the exact MPC-CBF problem of a step is

    min  J(U) = U' H U + f' U     s.t.  g_r(U) >= 0 for every row r = (i, j),   |U| <= u_max,

g_r(U) = h_j(p(k+i+1)) - (1 - gamma_j) h_j(p(k+i)) with the positions affine in
U, p(k+i) = p_free(k+i) + S_i U.  Each g_r is quadratic in U, with the constant
Hessian 2 S_{i+1}' S_{i+1} - 2 (1 - gamma_j) S_i' S_i: the curvature that the
SCP's linearized rows leave out, and the reason it converges only linearly.

Given a guess of the active set (barrier rows on their boundary, inputs on
their bound), Newton's method on the KKT conditions of the equality-constrained
problem (the SQP step with the exact Hessian of the Lagrangian,
W = 2 H - sum_r lambda_r Hess g_r, on the free inputs) converges quadratically
from a nearby plan: to machine precision in two or three iterations.  Its
result is accepted only as a strict local minimum of the exact problem: every
row left out holds, every multiplier (rows and bounds) has the right sign, the
active rows' gradients are independent, and W is positive definite on their
null space.  Rows that come out violated join the active set, inputs beyond
their bound are fixed there, multipliers of the wrong sign leave, and Newton
resumes (a primal-dual active-set method).  When the set does not settle in a
few rounds, or Newton does not converge fast, there is no answer and the
controller goes on with the SCP.  Nothing is approximate: the answer is a KKT
point to about 1e-12, or there is none.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg.lapack import dgesv, dposv, dpotrf, dtrtrs

from .prediction import Prediction

MAX_NEWTON = 8            # Newton iterations per set of active rows
MAX_ROUNDS = 3            # changes of the active rows before giving up
MAX_RELEASES = 3          # times inputs are freed from their bounds, per set of active rows
STATIONARITY = 1e-9       # |d L / d u| on the free inputs, cost units per input
BOUNDARY = 1e-11          # |g_r| of an active row, units of h
FEASIBLE = -1e-9          # g_r of a row left out must be at least this (units of h)
DUAL = -1e-9              # multipliers (rows and bounds) at least this, relative to the largest
BOX_ACTIVE = 1e-7         # an input within this fraction of u_max starts on its bound
CONTRACTION = 0.5         # a Newton step at most this fraction of the one before, once the bounds settle
PIVOT = 1e-10             # smallest pivot accepted in the second-order test


@dataclass(frozen=True)
class KKTPoint:
    """A strict local minimum of the exact problem and its multipliers."""

    U: np.ndarray             # (N, 2)
    multipliers: np.ndarray   # lambda_r per row (N, J), zero off the active set
    newton_iterations: int


class NewtonKKT:
    """Newton's method on the KKT conditions of one environment's exact problem."""

    def __init__(self, pred: Prediction, centers: np.ndarray, margins: np.ndarray):
        self.N, self.u_max = pred.N, pred.u_max
        self.centers, self.margins = centers, margins
        self.centers2 = np.hstack([centers, centers])                     # c_j twice, (J, 4)
        H, linear_map = pred.condensed_cost()
        self.H2 = 2.0 * H
        self.linear_x, self.linear_0 = linear_map[:, :4], linear_map[:, 4]
        n = 2 * self.N
        S = pred.S_p_u                                                     # d p(k+1+i) / dU, (N, 2, 2N)
        self.S_flat = np.ascontiguousarray(S.reshape(n, n))
        # row i couples p(k+i+1) (S[i]) and p(k+i) (S[i-1]); i = 0 has no input
        self.S_pairs = np.concatenate([S, np.concatenate([np.zeros((1, 2, n)), S[:-1]])], axis=1)
        self.S_x = pred.S_x
        self.diagonal = np.arange(n)

    def solve(self, x: np.ndarray, gamma: np.ndarray, U0: np.ndarray, active: np.ndarray,
              multipliers: np.ndarray | None = None) -> KKTPoint | None:
        """The strict local minimum Newton reaches from U0 (N, 2), rows ``active`` (N, J) active at
        first, or None.  multipliers: a first guess of lambda (N, J); else a least-squares estimate."""
        problem = _Problem(self, np.asarray(x, float), np.asarray(gamma, float))
        if problem.first_row_min < FEASIBLE:                               # rows i = 0: no input helps
            return None
        U = np.clip(np.asarray(U0, float).reshape(-1), -self.u_max, self.u_max)
        side = np.where(np.abs(U) >= self.u_max * (1.0 - BOX_ACTIVE), np.sign(U), 0.0)   # +-1 on a bound
        active = active.copy()
        active[0] = False
        lam = None if multipliers is None else multipliers[active]
        total = 0
        for _ in range(MAX_ROUNDS + 1):
            rows = _Rows(problem, active)
            out = rows.newton(U, side, lam)
            if out is None:
                return None
            U, side, lam, iterations, A = out
            total += iterations
            change = rows.changes(U, lam)
            if change is None:
                if not rows.strict_minimum(side, lam, A):
                    return None
                full = np.zeros(active.shape)
                full[active] = lam
                return KKTPoint(U.reshape(self.N, 2), full, total)
            active, lam = change
        return None


class _Problem:
    """The exact problem at one measured state."""

    def __init__(self, model: NewtonKKT, x: np.ndarray, gamma: np.ndarray):
        self.m = model
        self.omg = omg = 1.0 - gamma                                         # 1 - gamma_j
        self.weights = np.stack([np.ones_like(omg), np.ones_like(omg), -omg, -omg], axis=1)   # (J, 4)
        self.gr2 = gamma * model.margins**2                                   # gamma_j R_j^2
        p_free = (model.S_x @ x).reshape(model.N, 4)[:, :2]
        self.p_free = p_free
        self.p_pairs = np.hstack([p_free, np.vstack([x[:2], p_free[:-1]])])  # (p(k+i+1), p(k+i)) free, (N, 4)
        self.linear = model.linear_x @ x + model.linear_0
        d0 = x[:2] - model.centers
        self.h0 = (d0 * d0).sum(1) - model.margins**2
        d1 = p_free[0] - model.centers                                       # p(k+1) does not depend on U
        self.first_row_min = float(((d1 * d1).sum(1) - model.margins**2 - omg * self.h0).min(initial=np.inf))

    def residual(self, U: np.ndarray) -> np.ndarray:
        """g_r for every row (N, J); row i couples p(k+i) and p(k+i+1)."""
        P = self.p_free + (self.m.S_flat @ U).reshape(self.m.N, 2)
        diff = P[:, None, :] - self.m.centers
        h = (diff * diff).sum(2) - self.m.margins**2
        h[1:] -= self.omg * h[:-1]
        h[0] -= self.omg * self.h0
        return h


class _Rows:
    """One guess of the active rows, arranged for Newton's iterations.

    Row r = (i, j) is g_r = |d1|^2 - (1 - gamma_j) |d0|^2 - gamma_j R_j^2 with
    d1 = p(k+i+1) - c_j and d0 = p(k+i) - c_j.  The four coordinates of (d1, d0)
    are o_r + M_r U, so g_r = sum_k w_k (o_r + M_r U)_k^2 - gamma_j R_j^2 with
    w = (1, 1, -(1 - gamma_j), -(1 - gamma_j)): its gradient is 2 sum_k w_k d_k M_rk,
    its Hessian 2 M_r' diag(w) M_r.
    """

    def __init__(self, problem: _Problem, active: np.ndarray):
        m = problem.m
        self.problem, self.active = problem, active
        self.ai, self.aj = ai, aj = np.nonzero(active)
        self.C = len(ai)
        self.M = m.S_pairs[ai]                                                # (C, 4, 2N)
        self.M_flat = self.M.reshape(4 * self.C, len(m.S_flat))
        self.o = problem.p_pairs[ai] - m.centers2[aj]                         # (C, 4)
        self.w = problem.weights[aj]
        self.w_flat = self.w.reshape(-1)
        self.gr2 = problem.gr2[aj]

    def _rows(self, U):
        """g (C,) and its gradient (C, 2N) at U."""
        d = self.o + (self.M_flat @ U).reshape(self.C, 4)
        wd = self.w * d
        return (wd * d).sum(1) - self.gr2, 2.0 * np.matmul(wd[:, None, :], self.M)[:, 0, :]

    def hessian(self, lam) -> np.ndarray:
        """Hessian of the Lagrangian J - lambda' g: 2 H - sum_r lambda_r 2 M_r' diag(w) M_r."""
        H2 = self.problem.m.H2
        if not self.C:
            return H2
        return H2 - 2.0 * (self.M_flat.T * (np.repeat(lam, 4) * self.w_flat)) @ self.M_flat

    def newton(self, U, side, lam):
        """Newton on the KKT conditions, the active rows on their boundary: (U, side, lambda,
        iterations, the rows' gradients) or None.

        The bounds are settled on the way: an input the step takes past its bound is
        fixed there; once Newton has converged with the bounds it has, those whose
        multipliers have the wrong sign are freed and it goes on.  Inputs on a bound
        keep identity rows in the KKT matrix.
        """
        m, C = self.problem.m, self.C
        n, u_max = len(U), m.u_max
        K = np.zeros((n + C, n + C))
        U, side, last, releases = U.copy(), side.copy(), np.inf, 0
        bound = side != 0.0
        U[bound] = side[bound] * u_max
        for iteration in range(MAX_NEWTON + 1):
            g, A = self._rows(U)
            grad = m.H2 @ U + self.problem.linear
            if lam is None:
                lam = _least_squares(A[:, ~bound], grad[~bound])
            dL = grad - A.T @ lam
            if np.abs(dL[~bound]).max(initial=0.0) <= STATIONARITY and np.abs(g).max(initial=0.0) <= BOUNDARY:
                release = bound & (-side * dL < DUAL * max(1.0, np.abs(lam).max(initial=0.0)))
                if not release.any():
                    return U, side, lam, iteration, A
                if releases == MAX_RELEASES:
                    return None
                side[release], bound, last, releases = 0.0, bound & ~release, np.inf, releases + 1
            if iteration == MAX_NEWTON or C > n - bound.sum():
                return None
            free = ~bound
            A_free = A * free
            K[:n, :n] = self.hessian(lam) * np.outer(free, free)
            K[m.diagonal[bound], m.diagonal[bound]] = 1.0
            K[:n, n:] = A_free.T
            K[n:, :n] = A_free
            sol, info = dgesv(K, np.concatenate([-grad * free, -g]))[2:]
            size = np.abs(sol[:n]).max(initial=0.0)
            if info or not size <= CONTRACTION * last:                         # also catches nan
                return None
            U += sol[:n]
            lam = -sol[n:]
            beyond = free & (np.abs(U) > u_max)
            if beyond.any():                                                  # fixed on the bound it passed
                side[beyond] = np.sign(U[beyond])
                bound = side != 0.0
                U[beyond] = side[beyond] * u_max
                last = np.inf
            else:
                last = size if last < np.inf or iteration else np.inf
        return None

    def changes(self, U, lam):
        """The next (active rows, lambda) when these are wrong, else None: rows that come out
        violated join, rows whose multipliers have the wrong sign leave."""
        violated = self.problem.residual(U) < FEASIBLE
        violated[0] = False
        violated &= ~self.active
        leaving = lam < DUAL * max(1.0, np.abs(lam).max(initial=0.0))
        if not (violated.any() or leaving.any()):
            return None
        full = np.zeros(self.active.shape)
        full[self.active] = lam
        active = self.active | violated
        active[self.ai[leaving], self.aj[leaving]] = False
        return active, full[active]

    def strict_minimum(self, side, lam, A) -> bool:
        """Second-order sufficient conditions, the active rows' gradients independent.

        W, the Hessian of the Lagrangian on the free inputs, positive definite on
        the null space of A: when W is positive definite, with A W^-1 A' so too;
        otherwise the reduced Hessian Z' W Z, Z a basis of that null space.
        """
        free = np.flatnonzero(side == 0.0)
        if not len(free):                    # every input on its bound: a vertex of the bounds alone
            return not self.C                # (active rows on no free input are dependent)
        W = self.hessian(lam)[free[:, None], free]
        A = A[:, free]
        L, info = dpotrf(W, lower=1)
        if not info and np.diagonal(L).min(initial=np.inf) ** 2 > PIVOT:
            if not self.C:
                return True
            Y = dtrtrs(L, A.T, lower=1)[0]
            return _positive_definite(Y.T @ Y)
        if self.C > len(free):
            return False
        Q, R = np.linalg.qr(A.T, mode="complete")
        if np.abs(np.diagonal(R)).min(initial=np.inf) <= np.sqrt(PIVOT) * max(1.0, np.abs(R).max()):
            return False
        Z = Q[:, self.C:]
        return not Z.shape[1] or _positive_definite(Z.T @ W @ Z)     # a vertex: no direction left


def _positive_definite(M: np.ndarray) -> bool:
    L, info = dpotrf(M, lower=1)
    return not info and bool(np.diagonal(L).min(initial=np.inf) ** 2 > PIVOT * max(1.0, np.abs(M).max()))


def _least_squares(A: np.ndarray, b: np.ndarray) -> np.ndarray:
    """argmin |A' y - b|: the multipliers that best explain the gradient (zeros if A A' is singular)."""
    if not len(A):
        return np.zeros(0)
    y, info = dposv(A @ A.T, A @ b)[1:]
    return y if not info else np.zeros(len(A))
