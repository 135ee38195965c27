"""The changes of θ a session makes, each recorded as a history entry.

A prompt goes through the intent extractor f_int (``interpreter``) and the
parameter updater f_up (``interpreter/updater.py``), whose per-type state the
session keeps; ``/set`` sets one γ, ``/reset`` goes back to gamma0, ``/undo``
back to θ before the last change still in effect, ``/env`` to another
environment with θ kept.  Each change is appended to the history (``history.py``)
and the profile saved; the trial run after it is filed under it.

:class:`ThetaChanges` is the part of :class:`session.Session` that makes them; it
works on the session's ``theta``, ``update_state``, ``history`` and ``env``.
"""

from __future__ import annotations

from typing import Callable, Mapping, Sequence

from .history import Change, HistoryEntry, now, undone_text
from .interpreter.updater import state_from_dict, state_to_dict
from .outcome import feedback
from .theta import GAMMA_MAX, GAMMA_MIN, checked_gammas, match_type


class SessionError(ValueError):
    """A request the session cannot carry out; the message says why, in one line."""


class ThetaChanges:
    """Prompt, set, reset, undo and switch: the changes of θ, mixed into Session."""

    def _record(self, kind: str, before: Mapping[str, float], *, notes: Sequence[str] = (), state_before=None,
                **fields) -> Change:
        state = state_to_dict(state_before) if state_before else None
        entry = HistoryEntry(
            index=len(self.history) + 1, kind=kind, environment=self.env.name, gamma_before=dict(before),
            gamma_after=dict(self.theta), time=now(), updater_state=state, **fields,
        )
        self.history.append(entry)
        self._pending = len(self.history) - 1
        self._autosave()
        return Change(entry, tuple(notes))

    def prompt(self, prompt: str, confirm: Callable[[str], bool | None] | None = None) -> Change:
        """f_int then f_up: read one sentence and update theta and the updater's state
        (raises the interpreter's PromptError).

        An unsure reading (its ``question`` set, e.g. "Keep further from the
        aquarium?") is applied only when ``confirm(question)`` answers yes (True); on
        no (False), no answer (None: another line, Ctrl-C) or with no ``confirm``,
        theta stays and the note says why."""
        intent = self.interpreter().extract(prompt)
        marker, ask, unapplied = dict(intent.marker), getattr(intent, "question", None), None
        answer = confirm(ask) if ask is not None and confirm is not None else None
        if ask is not None and answer is not True:
            unapplied = (f"unsure, and not confirmed ({ask})" if confirm is None else
                         f"answered no to: {ask}" if answer is False else f"not answered: {ask}")
            marker = {t: 0 for t in marker}
        after, state, notes = self.updater.update(self.gamma, marker, self.update_constants, self.update_state,
                                                  feedback=feedback(self.current_trials, self.gamma))
        note = "; ".join([intent.note, *notes])
        if ask is not None:
            note += f"; not applied: {unapplied}" if unapplied else f"; confirmed: {ask}"
        before, state_before = dict(self.theta), self.update_state
        self.theta.update(after)
        self.update_state = state
        return self._record("prompt", before, prompt=intent.prompt, marker=marker, note=note,
                            state_before=state_before, notes=notes)     # the updater's remarks shown apart too

    def set_gamma(self, name: str, value: float) -> Change:
        """Set one type's gamma directly (``/set vase=0.3``); the type's case does not matter."""
        return self.set_gammas([(name, value)])

    def set_gammas(self, pairs) -> Change:
        """Set several types' gammas in one change (``/set vase=0.3 toy=0.2``, the pairs of
        ``theta.assignments``): all of them, or none when one names no type or is out of bounds."""
        try:
            values = checked_gammas(pairs, self.env.types, f"environment {self.env.name}")
        except ValueError as exc:
            raise SessionError(str(exc)) from None
        before, state_before = dict(self.theta), self.update_state
        self.theta.update(values)
        self.update_state = {k: v for k, v in state_before.items() if k not in values}   # a new start for their steps
        note = ", ".join(f"{t} set to {g:g}" for t, g in values.items())
        return self._record("set", before, note=note, state_before=state_before)

    def reset(self) -> Change:
        """theta back to gamma0 (the start values of every type)."""
        before, state_before = dict(self.theta), self.update_state
        self.theta = {t: self.gamma0.get(t, g) for t, g in self.theta.items()}
        self.update_state = {}
        return self._record("reset", before, note="θ back to gamma0", state_before=state_before)

    def undo(self) -> Change:
        """theta back to what it was before the last change still in effect; that
        history entry is marked ``undone``."""
        for k in range(len(self.history) - 1, -1, -1):
            entry = self.history[k]
            if entry.undoable:
                break
        else:
            raise SessionError("nothing to undo")
        before, state_before = dict(self.theta), self.update_state
        for name, g in entry.gamma_before.items():
            t = match_type(name, tuple(self.theta))      # an entry written as VASE undoes vase
            if t is not None:
                self.theta[t] = min(max(g, GAMMA_MIN), GAMMA_MAX)
        self.update_state = state_from_dict(entry.updater_state, f"history[{k}].updater_state")
        self.history[k] = entry.marked_undone()
        return self._record("undo", before, note=undone_text(entry), undoes=entry.index, state_before=state_before)

    def switch(self, name_or_path: str) -> Change:
        """Go to another environment, keeping theta (raises ConfigError)."""
        env = self.loader(name_or_path)
        before = dict(self.theta)
        self.env = env
        self._key = self._register(env)
        added = self._adopt_types(env) if any(t not in self.theta for t in env.types) else ""
        notes = (added,) if added else ()
        return self._record("env", before, notes=notes, note=added or f"now in environment {env.name}",
                            source=env.source)
