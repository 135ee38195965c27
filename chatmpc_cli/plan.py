"""A step's candidate plans and how a step ended: the exact barrier residuals and the safest choice."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# A barrier row counts as violated when the plan misses it by more than this, in
# units of h (m^2): well above the solver's accuracy (about 1e-8), far below
# anything visible (1e-5 m^2 is about 1e-5 m of distance at R = 0.5).
VIOLATION_TOLERANCE = 1e-5


@dataclass(frozen=True)
class Plan:
    """A candidate plan and its exact barrier residuals."""

    U: np.ndarray            # (N, 2)
    X: np.ndarray            # (N, 4)
    residual: np.ndarray     # h_j(p(k+i+1)) - (1 - gamma_j) h_j(p(k+i)), (N, J)

    @property
    def P(self) -> np.ndarray:
        return self.X[:, :2]


@dataclass(frozen=True)
class Outcome:
    """How a step's iterations ended."""

    plan: Plan
    iterations: int          # SCP iterations (0 when Newton's method answered from the warm start)
    converged: bool          # stopped on a convergence test (not on the cap or a solver failure)
    multipliers: np.ndarray | None = None    # lambda per row (N, J) when the plan is a Newton KKT point


def violation(plan: Plan) -> float:
    """Largest exact barrier shortfall (units of h); inf when the plan is not even finite."""
    worst = float(np.min(plan.residual, initial=0.0))
    return max(0.0, -worst) if np.isfinite(worst) else np.inf


def safest(*plans: Plan | None) -> Plan:
    """The first candidate that keeps the barrier, or else the one that misses it least."""
    candidates = [plan for plan in plans if plan is not None]
    for plan in candidates:
        if violation(plan) <= VIOLATION_TOLERANCE:
            return plan
    return min(candidates, key=violation)


def shifted(rows: np.ndarray) -> np.ndarray:
    """Per-row values (N, J) one step earlier; the last horizon step's kept, as the last input is repeated."""
    out = np.zeros_like(rows)
    out[1:-1] = rows[2:]
    out[-1] = rows[-1]
    return out
