"""The parameter updater f_up: how an update marker moves theta.

Three rules, each an :class:`Updater` with a name (``get_updater(name)``):

``paper``
    theta <- pow(d, s) * theta, the paper's rule (d = update_constant, a ratio
    above 1; 2 by default).  Between its grid points gamma0 * d**k nothing can
    be reached: a user whose wish lies between two of them is sent back and
    forth for ever.
``additive``
    theta <- theta + d * s, with d a step in gamma (``ADDITIVE_STEP`` unless a
    constant is given: an environment's update_constant is the paper's ratio).
``adaptive``
    remembers per type a bracket: ``low``, the gamma at which "closer" (+1)
    was last asked (the wish lies above it), and ``high``, where "further"
    (-1) was (the wish lies below).  With one side only known it takes the
    paper's step, gamma * d**s; with both, the next gamma is their geometric
    mean, a bisection in log gamma that reaches any band of a monotone
    response (the paper's rule visits only gamma0 * d**k).  A side that a new
    marker contradicts is dropped, and so is the far side of a bracket that
    has shrunk below d**(1/8) with the user still asking (the wish moved:
    another type's gamma changed the route, or a slip set that side).  A type
    asked about once gets the paper's step d, so ``prompts/paper.txt`` gives
    the paper's theta sequence.  The per-type state is an :class:`AdaptiveStep`.
    What the last trial showed (a :class:`Feedback`) refines this: the bracket of
    a type whose clearance moved while its gamma did not is dropped (it was
    measured on another route); a bisection step that changed nothing, asked
    again the same way, drops the bracket's far side (the flat step reaches
    past it).  Only the types a prompt asks about move, but one: a type whose
    clearance moved with another type's step (the route changed) remembers
    that type; when its own gamma then moves it no more ("no change", "at
    bound") and it is asked about again, that other type's gamma goes halfway
    back (in log gamma) to where it was, with a note saying so.

Every rule keeps gamma within [gamma_min, gamma_max] (theta.py), and none
ever moves a gamma against its marker, wherever the gamma starts, nor a gamma
the marker leaves at 0 (but for the step back above).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace
from typing import Any, Mapping, NamedTuple

from ..theta import GAMMA_MAX, GAMMA_MIN, update_constant_problem

MODES = ("multiplicative", "additive")
ADDITIVE_STEP = 0.1
COLLAPSED = 1.0 / 8      # a bracket narrower than d ** COLLAPSED is given up


def update_theta(
    theta: Mapping[str, float],
    marker: Mapping[str, int],
    update_constant: Mapping[str, float],
    mode: str = "multiplicative",
    gamma_min: float = GAMMA_MIN,
    gamma_max: float = GAMMA_MAX,
) -> tuple[dict[str, float], list[str]]:
    """f_up: theta <- pow(d, s) * theta (multiplicative) or theta + d * s (additive).

    Each gamma stays within [gamma_min, gamma_max], and a marker of -1 never
    raises a gamma nor +1 lowers one, wherever it starts (even outside the
    bounds); the notes say where a bound stopped an update.  Types of theta
    missing from the marker are left alone.
    """
    if mode not in MODES:
        raise ValueError(f"unknown update mode {mode!r}; expected {' or '.join(MODES)}")
    if not (math.isfinite(gamma_min) and math.isfinite(gamma_max) and 0 < gamma_min <= gamma_max <= 1):
        raise ValueError(f"need 0 < gamma_min <= gamma_max <= 1; got {gamma_min:g} and {gamma_max:g}")
    unknown = [t for t in marker if t not in theta]
    if unknown:
        raise ValueError(f"the marker names {unknown[0]!r}, which has no gamma")
    new: dict[str, float] = {}
    notes: list[str] = []
    for t, gamma in theta.items():
        s = int(marker.get(t, 0))
        if s not in (-1, 0, 1):
            raise ValueError(f"marker entry for {t!r} must be -1, 0 or +1; got {marker.get(t)!r}")
        gamma = float(gamma)
        if s == 0:
            new[t] = gamma
            continue
        d = float(update_constant[t])
        check_constant(t, d, mode)
        proposed = gamma * d**s if mode == "multiplicative" else gamma + d * s
        bounded = min(max(proposed, gamma_min), gamma_max)
        value = min(gamma, bounded) if s < 0 else max(gamma, bounded)
        bound, which = (gamma_min, "lower") if s < 0 else (gamma_max, "upper")
        if value == gamma:
            where = "at" if gamma == bound else "below" if s < 0 else "above"
            notes.append(f"{t}: gamma {gamma:.4g} is already {where} its {which} bound {bound:g}, so it stays")
        elif value != proposed:
            notes.append(f"{t}: gamma would be {proposed:.4g}, held at the {which} bound {bound:g}")
        new[t] = value
    return new, notes


def check_constant(name: str, d: float, mode: str = "multiplicative") -> None:
    """Raise ValueError unless d suits the rule: above 1 (a ratio) or positive (a step), at
    most MAX_UPDATE_CONSTANT (``theta.update_constant_problem``)."""
    problem = update_constant_problem(d, mode)
    if problem:
        raise ValueError(f"update constant for {name!r} {problem}")


@dataclass(frozen=True)
class AdaptiveStep:
    """What the adaptive rule remembers of one type."""

    last: int = 0                  # the last non-zero marker
    exponent: float = 1.0          # the last step taken was d ** exponent
    run: int = 0                   # prompts in the direction of ``last`` in a row
    low: float | None = None       # gamma where +1 was asked: the wish lies above
    high: float | None = None      # gamma where -1 was asked: the wish lies below
    route: str | None = None       # the type whose last step moved this type's clearance
    route_gamma: float | None = None   # that type's gamma before that step

    def step(self, gamma: float, s: int, d: float, outcome: str | None = None) -> tuple[float, "AdaptiveStep"]:
        """The proposed gamma (before the bounds) once marker ``s`` (non-zero) is asked at
        ``gamma``, and the new state; ``outcome`` is the label of this type's last step."""
        low, high = self.low, self.high
        if outcome == "no change" and self.last == s and low is not None and high is not None:
            low, high = (low, None) if s > 0 else (None, high)    # the flat step reaches past the far side
        low, high = (gamma, high) if s > 0 else (low, gamma)
        if low is not None and high is not None and high / low < d ** COLLAPSED:
            low, high = (low, None) if s > 0 else (None, high)    # contradicted or collapsed: the wish moved
        proposed = math.sqrt(low * high) if low is not None and high is not None else gamma * d ** s
        run = self.run + 1 if self.last == s else 1
        exponent = abs(math.log(proposed / gamma) / math.log(d))
        return proposed, replace(self, last=s, exponent=exponent, run=run, low=low, high=high)

    def unbracketed(self) -> "AdaptiveStep":
        return replace(self, low=None, high=None)

    def to_dict(self) -> dict:
        """The state as JSON; an unknown side of the bracket is left out."""
        return {k: v for k, v in asdict(self).items() if v is not None}

    @classmethod
    def from_dict(cls, data: Any, where: str = "state") -> "AdaptiveStep":
        """Read a state written by ``to_dict``; ValueError names the field when it is malformed."""
        if not isinstance(data, dict):
            raise ValueError(f"field '{where}' must be a mapping")
        last, exponent, run = data.get("last", 0), data.get("exponent", 1.0), data.get("run", 0)
        if isinstance(last, bool) or last not in (-1, 0, 1):
            raise ValueError(f"field '{where}.last' must be -1, 0 or +1; got {last!r}")
        if isinstance(exponent, bool) or not isinstance(exponent, (int, float)) or not 0 < exponent < math.inf:
            raise ValueError(f"field '{where}.exponent' must be a positive number; got {exponent!r}")
        if isinstance(run, bool) or not isinstance(run, int) or run < 0:
            raise ValueError(f"field '{where}.run' must be a count; got {run!r}")
        sides = []
        for name in ("low", "high"):
            v = data.get(name)
            if v is not None and (isinstance(v, bool) or not isinstance(v, (int, float)) or not 0 < v < math.inf):
                raise ValueError(f"field '{where}.{name}' must be a positive gamma or null; got {v!r}")
            sides.append(None if v is None else float(v))
        route, route_gamma = data.get("route"), data.get("route_gamma")
        if (route is None) != (route_gamma is None) or route is not None and not isinstance(route, str):
            raise ValueError(f"field '{where}.route' must be a type name given with route_gamma, or null")
        if route_gamma is not None and (isinstance(route_gamma, bool) or not isinstance(route_gamma, (int, float))
                                        or not 0 < route_gamma < math.inf):
            raise ValueError(f"field '{where}.route_gamma' must be a positive gamma or null; got {route_gamma!r}")
        return cls(int(last), float(exponent), run, *sides, route,
                   None if route_gamma is None else float(route_gamma))


UpdateState = Mapping[str, AdaptiveStep]


class Feedback(NamedTuple):
    """What the trial after the last prompt showed (``outcome.feedback``): the outcome label
    of each type that prompt asked about, the types whose clearance moved while their
    gamma did not, and the gammas that prompt moved (their values before)."""

    outcome: Mapping[str, str] | None = None
    drifted: frozenset = frozenset()
    moved: Mapping[str, float] | None = None     # the types whose gamma the last prompt moved: gamma before


class Update(NamedTuple):
    """What f_up returns: the new theta, the updater's new state, and remarks on bounds."""

    theta: dict[str, float]
    state: dict[str, AdaptiveStep]
    notes: list[str]


class Updater:
    """A rule f_up(theta, marker) with a name; subclasses set ``name`` and ``mode``."""

    name = "paper"
    mode = "multiplicative"
    summary = "θ ← pow(d, s) ⊙ θ"

    def constants(self, update_constant: Mapping[str, float], override: float | None = None) -> dict[str, float]:
        """The update constant per type: ``override`` for every type when given, else the
        environment's (the paper's ratio d)."""
        if override is not None:
            return {t: float(override) for t in update_constant}
        return {t: float(d) for t, d in update_constant.items()}

    def update(self, theta: Mapping[str, float], marker: Mapping[str, int], update_constant: Mapping[str, float],
               state: UpdateState | None = None, gamma_min: float = GAMMA_MIN,
               gamma_max: float = GAMMA_MAX, feedback: Feedback | None = None) -> Update:
        new, notes = update_theta(theta, marker, update_constant, self.mode, gamma_min, gamma_max)
        return Update(new, dict(state or {}), notes)

    def __repr__(self) -> str:
        return f"<updater {self.name}>"


class PaperUpdater(Updater):
    pass


class AdditiveUpdater(Updater):
    name = "additive"
    mode = "additive"
    summary = "θ ← θ + d ⊙ s"

    def constants(self, update_constant, override=None):
        step = ADDITIVE_STEP if override is None else float(override)
        return {t: step for t in update_constant}


class AdaptiveUpdater(Updater):
    name = "adaptive"
    summary = "θ ← pow(d, e ⊙ s) ⊙ θ until a type is bracketed, then the bracket's log-midpoint"

    def update(self, theta, marker, update_constant, state=None, gamma_min=GAMMA_MIN, gamma_max=GAMMA_MAX,
               feedback=None):
        feedback = feedback or Feedback()
        outcome = dict(feedback.outcome or {})
        state = _rerouted(dict(state or {}), theta, feedback)
        unknown = [t for t in marker if t not in theta]
        if unknown:
            raise ValueError(f"the marker names {unknown[0]!r}, which has no gamma")
        steps, new_state = {}, dict(state)
        for t in theta:
            s = int(marker.get(t, 0))
            if s == 0:
                continue
            if s not in (-1, 1):
                raise ValueError(f"marker entry for {t!r} must be -1, 0 or +1; got {marker.get(t)!r}")
            d, gamma = float(update_constant[t]), float(theta[t])
            check_constant(t, d)
            proposed, new_state[t] = state.get(t, AdaptiveStep()).step(gamma, s, d, outcome.get(t))
            steps[t] = (proposed / gamma) ** s
        new, notes = update_theta(theta, marker, {**dict(update_constant), **steps}, "multiplicative",
                                  gamma_min, gamma_max)
        for t in theta:
            st = state.get(t)
            if marker.get(t) and outcome.get(t) in ("no change", "at bound") and st is not None and \
                    st.route in theta and not marker.get(st.route) and new[st.route] != st.route_gamma:
                u, back = st.route, math.sqrt(float(theta[st.route]) * st.route_gamma)
                new[u] = min(max(back, gamma_min), gamma_max)
                notes.append(f"{u}: gamma {float(theta[u]):.4g} -> {new[u]:.4g}, halfway back to {st.route_gamma:.4g}: "
                             f"the {t}'s clearance moved with the {u}'s gamma, not its own")
        return Update(new, new_state, notes)


def _rerouted(state: dict, theta: Mapping[str, float], feedback: Feedback) -> dict:
    """The states once a trial is seen: a type whose clearance moved while its gamma did not
    loses its bracket (measured on another route) and remembers the type whose step moved
    it (of the prompt's steps, the largest in log gamma), and that type's gamma before."""
    moved = {u: g for u, g in (feedback.moved or {}).items() if u in theta and g > 0 and theta[u] != g}
    cause = max(moved, key=lambda u: abs(math.log(float(theta[u]) / moved[u])), default=None)
    for t in feedback.drifted:
        st = state.get(t, AdaptiveStep()).unbracketed()
        state[t] = replace(st, route=cause, route_gamma=moved.get(cause)) if cause not in (None, t) else st
    return state


UPDATERS: dict[str, Updater] = {u.name: u for u in (PaperUpdater(), AdditiveUpdater(), AdaptiveUpdater())}
ALIASES = {"multiplicative": "paper"}
DEFAULT_UPDATER = "adaptive"
UPDATER_NAMES = tuple(UPDATERS)


def get_updater(name: "str | Updater") -> Updater:
    """The updater called ``name`` (``multiplicative`` is the paper's); ValueError otherwise."""
    if isinstance(name, Updater):
        return name
    key = ALIASES.get(str(name).strip().lower(), str(name).strip().lower())
    if key not in UPDATERS:
        raise ValueError(f"unknown updater {name!r}; expected {', '.join(UPDATER_NAMES)}")
    return UPDATERS[key]


def state_to_dict(state: UpdateState) -> dict:
    return {t: s.to_dict() for t, s in state.items()}


def state_from_dict(data: Any, where: str = "updater_state") -> dict[str, AdaptiveStep]:
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ValueError(f"field '{where}' must be a mapping of type to state")
    return {str(t): AdaptiveStep.from_dict(v, f"{where}.{t}") for t, v in data.items()}
