"""Outcome feedback: did the last prompt move the robot the way it asked?

After a trial, for each type the prompt asked about (a non-zero marker), the
minimum clearance before and after is compared with what was asked:

    as asked    the clearance moved the asked way (by more than TOLERANCE)
    opposite    it moved the other way (the route changed: "keep away from the
                cat" can send the robot between two cats)
    no change   it stayed within TOLERANCE although gamma moved (the response
                of the clearance to gamma is a staircase with flat steps)
    at bound    gamma is at its bound in the asked direction, so the prompt
                could not move it (or no further than the bound) and the
                clearance did not move the asked way

:func:`judge` gives the labels; :func:`explain` the sentences shown after a
trial in the chat and in replay, saying plainly what happens next when it went
wrong; :func:`feedback` what the updater is told of the last trial.  Nothing
here prints.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

from .interpreter.updater import Feedback
from .terminal import metres
from .theta import GAMMA_MAX, GAMMA_MIN

LABELS = ("as asked", "opposite", "no change", "at bound")
TOLERANCE = 0.005      # metres: a smaller change of the clearance counts as none


@dataclass(frozen=True)
class Outcome:
    """What one prompt did to the clearance of one obstacle type."""

    type: str
    marker: int                  # what was asked: -1 keep further away, +1 may come closer
    label: str                   # one of LABELS
    clearance_before: float      # minimum clearance of the type, metres
    clearance_after: float
    gamma_before: float
    gamma_after: float

    @property
    def wanted(self) -> str:
        return "further away" if self.marker < 0 else "closer"


def judge(marker: Mapping[str, int], gamma_before: Mapping[str, float], gamma_after: Mapping[str, float],
          clearance_before: Mapping[str, float], clearance_after: Mapping[str, float],
          tolerance: float = TOLERANCE) -> dict[str, Outcome]:
    """The outcome for every type with a non-zero marker and a clearance before and after."""
    out: dict[str, Outcome] = {}
    for t, s in marker.items():
        if not s or t not in clearance_before or t not in clearance_after or t not in gamma_after:
            continue
        before, after = float(clearance_before[t]), float(clearance_after[t])
        gained = (after - before) * (-s)          # > 0 when it moved the asked way
        g_after = float(gamma_after[t])
        at_bound = g_after <= GAMMA_MIN if s < 0 else g_after >= GAMMA_MAX
        if gained > tolerance:
            label = "as asked"
        elif gained < -tolerance:
            label = "opposite"
        else:
            label = "at bound" if at_bound else "no change"
        out[t] = Outcome(t, int(s), label, before, after, float(gamma_before.get(t, g_after)), g_after)
    return out


def explain(outcomes: Mapping[str, Outcome], updater=None, state: Mapping | None = None,
            update_constant: Mapping[str, float] | None = None) -> list[str]:
    """One line per outcome; when it went wrong, what happens next with ``updater``
    (its next step from ``state`` if the same is asked again) or what to do instead."""
    lines = []
    for t, o in outcomes.items():
        moved = f"clearance {metres(o.clearance_before)} → {metres(o.clearance_after)} m"
        if o.label == "as asked":
            lines.append(f"{t}: {moved}, {o.wanted} as asked.")
        elif o.label == "opposite":
            went = "closer" if o.marker < 0 else "further away"
            lines.append(f"{t}: {moved}: {went}, the opposite of what was asked (the route changed). "
                         + _next(o, updater, state, update_constant)
                         + f" /undo puts γ back to {o.gamma_before:.3g}.")
        elif o.label == "no change":
            lines.append(f"{t}: {moved}: no change; γ {o.gamma_before:.3g} → {o.gamma_after:.3g} made no "
                         f"difference here. " + _next(o, updater, state, update_constant))
        else:
            lines.append(_at_bound(o))
    return lines


def _next(o: Outcome, updater, state, update_constant) -> str:
    """What asking the same again would do to gamma."""
    if updater is None or update_constant is None or o.type not in update_constant:
        return "Asking again moves γ one more step the same way."
    steps = {o.type: state[o.type]} if state and o.type in state else {}
    after, _, _ = updater.update({o.type: o.gamma_after}, {o.type: o.marker}, {o.type: update_constant[o.type]},
                                 steps, feedback=Feedback({o.type: o.label}))
    g = after[o.type]
    bound = " (its bound)" if g in (GAMMA_MIN, GAMMA_MAX) else ""
    text = f"Asking again moves γ {o.gamma_after:.3g} → {g:.3g}{bound}"
    if updater.name == "adaptive":
        text += "; if a step goes too far, say so and the next γ lies halfway (in log γ) back"
    return text + "."


def _at_bound(o: Outcome) -> str:
    if o.marker < 0:
        return (f"{o.type}: γ is at its lower bound {GAMMA_MIN:g} and cannot go further (clearance "
                f"{metres(o.clearance_after)} m). To keep further from the {o.type}, give it a larger margin in the "
                f"environment file, or let the robot pass closer to the other obstacles.")
    return (f"{o.type}: γ is at its upper bound {GAMMA_MAX:g}, the loosest barrier, and cannot go further "
            f"(clearance {metres(o.clearance_after)} m). To pass closer to the {o.type}, give it a smaller margin "
            f"in the environment file.")


def labels(outcomes: Mapping[str, Outcome]) -> dict[str, str]:
    """``{type: label}``, the form kept in replay's JSON record."""
    return {t: o.label for t, o in outcomes.items()}


def feedback(trials: Sequence, gamma: Mapping[str, float]) -> Feedback:
    """What the last of ``trials`` (Trial objects of one environment) shows the updater, when
    it ran at ``gamma``, the current theta (else nothing): the outcome labels of the prompt
    before it, and the types whose clearance moved by more than TOLERANCE from the trial
    before while their gamma did not (another type's gamma changed the route)."""
    if not trials or dict(trials[-1].gamma) != dict(gamma):
        return Feedback()
    last, drifted, moved = trials[-1], frozenset(), {}
    if len(trials) >= 2:
        before, after = trials[-2].episode.min_clearance_by_type(), last.episode.min_clearance_by_type()
        drifted = frozenset(t for t, c in after.items() if t in before and t in trials[-2].gamma
                            and trials[-2].gamma[t] == last.gamma.get(t) and abs(c - before[t]) > TOLERANCE)
        moved = {t: g for t, g in trials[-2].gamma.items() if last.gamma.get(t, g) != g}
    return Feedback(labels(last.outcome), drifted, moved)


def of_trials(marker: Mapping[str, int] | None, previous, trial, types: Sequence[str]) -> dict[str, Outcome]:
    """The outcome of the prompt between two trials (Trial objects) of one environment."""
    if not marker or previous is None:
        return {}
    asked = {t: s for t, s in marker.items() if t in types}
    return judge(asked, previous.gamma, trial.gamma, previous.episode.min_clearance_by_type(),
                 trial.episode.min_clearance_by_type())


def without_trial(session, change) -> dict[str, Outcome]:
    """The outcome of a prompt after which no trial runs (theta unchanged in the session's
    environment): the clearance stays that of its last trial there."""
    trials = session.current_trials
    if change.kind != "prompt" or not change.marker or not trials:
        return {}
    last = trials[-1].episode.min_clearance_by_type()
    asked = {t: s for t, s in change.marker.items() if t in session.env.types}
    return judge(asked, change.gamma_before, change.gamma_after, last, last)


def session_lines(session, outcomes: Mapping[str, Outcome]) -> list[str]:
    """:func:`explain` with the session's updater, its state and constants."""
    return explain(outcomes, session.updater, session.update_state, session.update_constants)
