"""The prediction model over the horizon and the cost of a plan.

With U = [u(k); ...; u(k+N-1)] the predicted states stack as

    x(k+1..k+N) = S_x x(k) + S_u U,

S_x = [A; A^2; ...; A^N] and S_u block lower triangular with blocks A^(i-l) B.
The cost of a plan is

    J = sum_{i=1..N} x~(k+i)' Q x~(k+i) + u(k+i-1)' R u(k+i-1)  +  x~(k+N)' P x~(k+N),

x~ = x - [goal, 0, 0], with diagonal Q, R and P.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .environment import Environment
from .plant import matrices


@dataclass(frozen=True)
class Prediction:
    """x(k+1..k+N) = S_x x(k) + S_u U and the plan cost, for one environment."""

    N: int
    A: np.ndarray            # (4, 4)
    B: np.ndarray            # (4, 2)
    S_x: np.ndarray          # (4N, 4)
    S_u: np.ndarray          # (4N, 2N)
    Q: np.ndarray            # diagonal weights, (4,)
    R: np.ndarray            # (2,)
    P: np.ndarray            # terminal, (4,)
    x_goal: np.ndarray       # (4,)
    u_max: float

    @property
    def finite(self) -> bool:
        """False when dt and the horizon make the predicted states overflow."""
        return bool(np.all(np.isfinite(self.S_u)) and np.all(np.isfinite(self.S_x)))

    @property
    def S_p_u(self) -> np.ndarray:
        """d p(k+1+i) / dU, (N, 2, 2N): the position rows of S_u."""
        return self.S_u.reshape(self.N, 4, 2 * self.N)[:, :2, :]

    def free_positions(self, x: np.ndarray) -> np.ndarray:
        """p(k+1..k+N) under U = 0, (N, 2)."""
        return (self.S_x @ x).reshape(self.N, 4)[:, :2]

    def states(self, x: np.ndarray, U: np.ndarray) -> np.ndarray:
        """x(k+1..k+N) (N, 4) under inputs U (N, 2)."""
        return (self.S_x @ x + self.S_u @ U.reshape(-1)).reshape(self.N, 4)

    def cost(self, X: np.ndarray, U: np.ndarray) -> float:
        err = X - self.x_goal
        return float(np.sum(err * err * self.Q) + np.sum(U * U * self.R) + np.sum(err[-1] ** 2 * self.P))

    def state_weights(self) -> np.ndarray:
        """Weight of each predicted state coordinate in J, (N, 4): Q, and Q + P at i = N."""
        weights = np.tile(self.Q, (self.N, 1))
        weights[-1] += self.P
        return weights

    def condensed_cost(self) -> tuple[np.ndarray, np.ndarray]:
        """J = U' H U + (L x(k) + l0)' U + const, as (H, [L, l0]) with the inputs only."""
        W = np.diag(self.state_weights().reshape(-1))
        with np.errstate(over="ignore", invalid="ignore"):          # an overflowing dt is reported elsewhere
            H = self.S_u.T @ W @ self.S_u + np.kron(np.eye(self.N), np.diag(self.R))
            linear = 2.0 * self.S_u.T @ W
        return 0.5 * (H + H.T), np.hstack([linear @ self.S_x, -(linear @ np.tile(self.x_goal, self.N))[:, None]])


def prediction(env: Environment) -> Prediction:
    """The prediction model of an environment's controller settings."""
    cfg = env.controller
    N = cfg.horizon
    with np.errstate(over="ignore", invalid="ignore"):
        A, B = matrices(cfg.dt)
        powers = [np.linalg.matrix_power(A, i) for i in range(N + 1)]
        S_u = np.zeros((4 * N, 2 * N))
        for i in range(N):
            for l in range(i + 1):
                S_u[4 * i : 4 * i + 4, 2 * l : 2 * l + 2] = powers[i - l] @ B
        S_x = np.vstack(powers[1:])
    return Prediction(
        N=N, A=A, B=B, S_x=S_x, S_u=S_u,
        Q=np.asarray(cfg.Q, float), R=np.asarray(cfg.R, float), P=np.asarray(cfg.P, float),
        x_goal=env.x_goal, u_max=float(cfg.u_max),
    )

