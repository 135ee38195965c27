"""Newton's method inside the controller's step (newton.py does the mathematics).

It is tried in two places.  Before the SCP: from the warm start, with the last
plan's active rows (and multipliers) shifted one step, which is most often the
answer and takes two or three Newton iterations.  Between SCP iterations: from
an iterate, with its active cones, once per set of active cones and only when
their directions turn little (where Newton converges).  What it returns is a
strict local minimum of the exact problem (newton.py checks it), and a plan
that keeps the barrier is improved on or not at all: a KKT point of higher
cost is another local minimum, not the one the SCP descends to.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from .newton import NewtonKKT
from .plan import VIOLATION_TOLERANCE, Outcome, Plan, shifted, violation
from .subproblem import Geometry

# Rows this close to active (units of h) in a plan the SCP returned are the next
# step's first guess of the active set.
ACTIVE_GUESS = 1e-6
# Newton is tried from an SCP iterate once its active cones' directions turn less than this (radians).
NEAR_CONVERGED_TURN = 0.1
# Cost units: a Newton answer may cost this much more than the safe plan it starts from (rounding).
COST_SLACK = 1e-9


class Refinement:
    """Newton's method from the warm start and from SCP iterates; remembers the active rows."""

    def __init__(self, newton: NewtonKKT, plan: Callable[..., Plan], cost: Callable[..., float]):
        """plan(x, geometry, U): the Plan of inputs U; cost(X, U): the MPC cost."""
        self.newton, self._plan, self._cost = newton, plan, cost
        self.reset()

    def reset(self) -> None:
        self._active: np.ndarray | None = None          # the last plan's active rows, one step earlier
        self._multipliers: np.ndarray | None = None     # and their multipliers, when known

    def from_last_active_set(self, x, geometry: Geometry, warm: Plan) -> Outcome | None:
        """The step's answer when Newton reaches it from the warm start and the last active rows."""
        if self._active is None:
            return None
        return self._refine(x, geometry, warm, self._active, self._multipliers, iterations=0)

    def from_iterate(self, x, geometry: Geometry, plan: Plan, rows, cone: np.ndarray, turn: np.ndarray,
                     tried: set, iterations: int) -> Outcome | None:
        """The step's answer when Newton reaches it from an SCP iterate and its active cones ``cone``
        (whose directions turned by ``turn``); each set of active cones is tried once per step."""
        if not len(rows) or np.abs(turn[cone]).max(initial=0.0) > NEAR_CONVERGED_TURN:
            return None
        active = np.zeros(plan.residual.shape, bool)
        active[rows.step[cone], rows.obstacle[cone]] = True
        key = active.tobytes()
        if key in tried:
            return None
        tried.add(key)
        return self._refine(x, geometry, plan, active, None, iterations)

    def remember(self, outcome: Outcome) -> None:
        """The next step starts from this plan's active rows (and multipliers), one step earlier."""
        if outcome.multipliers is not None:
            self._multipliers = shifted(outcome.multipliers)
            self._active = self._multipliers > 0
        elif violation(outcome.plan) <= VIOLATION_TOLERANCE:
            self._active, self._multipliers = shifted(outcome.plan.residual <= ACTIVE_GUESS), None
        else:
            self._active = self._multipliers = None

    def _refine(self, x, geometry: Geometry, plan: Plan, active, multipliers, iterations: int) -> Outcome | None:
        kkt = self.newton.solve(x, geometry.gamma, plan.U, active, multipliers)
        if kkt is None:
            return None
        new = self._plan(x, geometry, kkt.U)
        if violation(plan) <= 0.0 and self._cost(new.X, new.U) > self._cost(plan.X, plan.U) + COST_SLACK:
            return None
        return Outcome(new, iterations, True, kkt.multipliers)
