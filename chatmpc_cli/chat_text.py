"""The words of the chat: a turn at a glance, /history and /undo in trials and prompts.

Every function returns rich markup (user-supplied text made inert by
``terminal.shown``) and prints nothing; ``chat.py`` prints.
"""

from __future__ import annotations

from typing import Mapping, Sequence

from .history import undone_text
from .terminal import metres, shown

SIGN = {-1: "−1", 0: "0", 1: "+1"}
MAX_TYPES_SHOWN = 6
CLEARANCE_CHANGE = 5e-4          # metres: a smaller change of a clearance is "the same"


def _types(items: list[str]) -> str:
    more = len(items) - MAX_TYPES_SHOWN
    return "  ".join(items[:MAX_TYPES_SHOWN]) + (f"  [dim]+{more} more[/]" if more > 0 else "")


def format_marker(marker: Mapping[str, int]) -> str:
    """``vase −1  toy 0``: the update marker, one entry per type."""
    return _types([f"{shown(t, 40)} {SIGN.get(int(s), s)}" for t, s in marker.items()])


def arrow(before: float | None, after: float) -> str:
    if before is None:
        return f"{after:.4g} (new)"
    if abs(before - after) <= 1e-12 * max(1.0, abs(after)):
        return f"{after:.4g}"
    return f"{before:.4g} → [bold]{after:.4g}[/]"


def format_theta(before: Mapping[str, float], after: Mapping[str, float], types: Sequence[str]) -> str:
    """``vase 0.4 → 0.2  toy 0.4``: θ of the environment's types, changes in bold; unchanged types
    are left out when there are many."""
    changed = [t for t in types if before.get(t) != after[t]]
    chosen = types if len(types) <= MAX_TYPES_SHOWN else changed or list(types)
    text = _types([f"{shown(t, 40)} {arrow(before.get(t), after[t])}" for t in chosen])
    left = len(types) - len(chosen)
    return text + (f"  [dim](the other {left} unchanged)[/]" if left > 0 and chosen is changed else "")


def _clearances(env, episode) -> dict[str, float]:
    return episode.min_clearance_by_type()


def trial_line(env, trial, previous=None) -> str:
    """``Trial 2  goal in 23 steps (4.6 s) · min clearance vase 0.915 → 1.265 m, toy 0.915 → 0.567 m``."""
    e = trial.episode
    seconds = e.steps * env.controller.dt
    parts = [f"goal in {e.steps} steps ({seconds:.1f} s)" if e.reached_goal
             else f"[bold red]goal not reached[/] in {e.steps} steps (max_steps)"]
    if previous is not None and previous.episode.steps != e.steps:
        parts[0] += f" [dim](was {previous.episode.steps})[/]"
    parts.append("min clearance " + route_change(env, trial, previous))
    if e.softened_steps:
        parts.append(f"[bold red]barrier softened at {e.softened_steps} steps[/] (no safe input there)")
    return f"[bold]Trial {trial.number}[/]  " + " · ".join(parts)


def route_change(env, trial, previous=None) -> str:
    """How near the robot came to each type, and how that changed since the trial before."""
    now = _clearances(env, trial.episode)
    before = _clearances(env, previous.episode) if previous is not None else {}
    items, same = [], 0
    for t, c in now.items():
        b = before.get(t)
        if b is None:
            items.append(f"{shown(t, 40)} {metres(c)}")
        elif abs(c - b) > CLEARANCE_CHANGE:
            items.append(f"{shown(t, 40)} {metres(b)} → [bold]{metres(c)}[/]")
        else:
            same += 1
            if len(now) <= MAX_TYPES_SHOWN:
                items.append(f"{shown(t, 40)} {metres(c)}")
    text = ", ".join(items[:MAX_TYPES_SHOWN]) + " m"
    if len(items) > MAX_TYPES_SHOWN:
        text += f" [dim]+{len(items) - MAX_TYPES_SHOWN} more[/]"
    if previous is not None and len(now) > MAX_TYPES_SHOWN and same:
        text += f" [dim]({same} types as before)[/]"
    return text


def trial_heading(env, trial) -> str:
    """``Trial 1 in A (no prompt)`` for the start of a session or an environment."""
    what = f"“{shown(trial.prompt)}”" if trial.prompt else "no prompt"
    return f"Trial {trial.number} in {shown(env.name, 60)} ({what})"


def entry_of_trial(history, environment: str, number: int, since: int = 0):
    """The history entry (from index ``since`` on) whose trial is ``number`` in ``environment``."""
    for entry in history[since:]:
        if entry.trial_number == number and entry.trial and entry.trial.get("environment") == environment:
            return entry
    return None


def undo_text(history, change) -> str:
    """What /undo undid, in trials and prompts: ``undid “...” (the prompt before Trial 3)``."""
    undone = next((h for h in history if h.index == change.entry.undoes), None)
    if undone is None:
        return shown(change.note)
    return undone_text(undone, shown)


def history_lines(session, since: int) -> list[str]:
    """/history: the trials of this session in the current environment with their prompts and θ."""
    env = session.env
    lines = [f"Trials in {shown(env.name, 60)} this session:"]
    for trial in session.current_trials:
        entry = entry_of_trial(session.history, env.name, trial.number, since)
        if trial.prompt:
            what = f"“{shown(trial.prompt, 80)}”"
        elif entry is not None and entry.kind == "undo":
            what = undo_text(session.history, _Change(entry))
        elif entry is not None and entry.kind in ("set", "reset", "env"):
            what = f"/{entry.kind}" + (f": {shown(entry.note, 60)}" if entry.note else "")
        else:
            what = "(no prompt)"
        undone = "  [yellow](undone)[/]" if entry is not None and entry.undone else ""
        gammas = "  ".join(f"{shown(t, 30)} {g:.4g}" for t, g in list(trial.gamma.items())[:MAX_TYPES_SHOWN])
        e = trial.episode
        goal = f"{e.steps} steps" if e.reached_goal else "[red]goal not reached[/]"
        lines.append(f"  Trial {trial.number:<3d} {what}{undone}  [dim]γ {gammas} · {goal}[/]")
    total = sum(1 for h in session.history if h.trial is not None)
    lines.append(f"  [dim]{total} trials in the profile, in all sessions[/]" if session.profile_path else "")
    return [line for line in lines if line]


class _Change:
    """Just enough of a session Change for undo_text."""

    def __init__(self, entry):
        self.entry = entry
        self.note = entry.note
