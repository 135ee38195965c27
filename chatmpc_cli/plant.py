"""The plant P: the paper's planar double integrator x(k+1) = A x(k) + B u(k)."""

from __future__ import annotations

import numpy as np


def matrices(dt: float) -> tuple[np.ndarray, np.ndarray]:
    """A and B of the double integrator with state [x1, x2, v1, v2] and input [a1, a2]."""
    A = np.eye(4)
    A[0, 2] = A[1, 3] = dt
    B = np.zeros((4, 2))
    B[2, 0] = B[3, 1] = dt
    return A, B


class Plant:
    """x(k+1) = A x(k) + B u(k); the evaluation output z is computed by the episode."""

    def __init__(self, dt: float):
        self.dt = float(dt)
        self.A, self.B = matrices(self.dt)

    def step(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        return self.A @ np.asarray(x, dtype=float) + self.B @ np.asarray(u, dtype=float)
