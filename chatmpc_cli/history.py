"""The history of theta: one entry per change (a prompt, /set, /undo, /reset, /env) or start.

An entry is a frozen record; what happens to it later (its trial ran, it was
undone) makes a new record in its place.  ``to_dict`` and ``from_dict`` are the
profile's JSON form; ``from_dict`` checks every field, so a malformed entry in a
profile is refused with one line instead of failing later.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace
from datetime import datetime, timezone
from typing import Any, Mapping


KINDS = ("start", "prompt", "set", "undo", "reset", "env")
UNDOABLE = ("prompt", "set", "reset")


def undone_text(entry: "HistoryEntry", show=str) -> str:
    """What an /undo undid, in prompts and trials: ``undid “...” (the prompt before Trial 3)``;
    ``show`` makes the prompt printable (the chat's terminal.shown)."""
    what = f"“{show(entry.prompt)}”" if entry.prompt else f"/{entry.kind}"
    trial = entry.trial_number
    where = f" (the {'prompt' if entry.prompt else 'change'} before Trial {trial})" if trial is not None else ""
    return f"undid {what}{where}"


def now() -> str:
    return datetime.now(timezone.utc).astimezone().isoformat(timespec="seconds")


class HistoryError(ValueError):
    """A history entry that is not well formed; the message names the field."""


@dataclass(frozen=True)
class HistoryEntry:
    index: int                               # 1, 2, ... in the profile
    kind: str                                # one of KINDS
    environment: str
    gamma_before: dict[str, float]
    gamma_after: dict[str, float]
    time: str = ""
    prompt: str | None = None
    marker: dict[str, int] | None = None
    note: str = ""
    trial: dict | None = None                # what the profile keeps of the trial that followed
    undone: bool = False
    undoes: int | None = None                # for kind "undo": the entry it undid
    source: str | None = None                # for kind "env": the environment file
    updater_state: dict | None = None        # the updater's per-type state before this entry (adaptive steps)

    @property
    def changed(self) -> bool:
        """Did this entry change theta?"""
        return set(self.gamma_before) != set(self.gamma_after) or any(
            not math.isclose(self.gamma_before[t], g, rel_tol=1e-12) for t, g in self.gamma_after.items()
        )

    @property
    def undoable(self) -> bool:
        return self.kind in UNDOABLE and self.changed and not self.undone

    @property
    def trial_number(self) -> int | None:
        return self.trial.get("trial") if isinstance(self.trial, dict) else None

    def with_trial(self, summary: dict) -> "HistoryEntry":
        return replace(self, trial=summary)

    def marked_undone(self) -> "HistoryEntry":
        return replace(self, undone=True)

    def to_dict(self) -> dict:
        out = asdict(self)
        out["changed"] = self.changed
        return {k: v for k, v in out.items() if v is not None or k in ("prompt", "marker", "trial")}

    @classmethod
    def from_dict(cls, data: Any, where: str) -> "HistoryEntry":
        """Check and read one entry of a profile; ``where`` names it in errors (``history[3]``)."""
        if not isinstance(data, dict):
            raise HistoryError(f"field '{where}' must be a mapping")

        def get(key, kinds, default=None, required=False):
            if key not in data or data[key] is None:
                if required:
                    raise HistoryError(f"field '{where}.{key}' is missing")
                return default
            value = data[key]
            if not isinstance(value, kinds) or isinstance(value, bool) and bool not in kinds:
                raise HistoryError(f"field '{where}.{key}' has the wrong kind of value: {type(value).__name__}")
            return value

        kind = get("kind", (str,), required=True)
        if kind not in KINDS:
            raise HistoryError(f"field '{where}.kind' must be one of {', '.join(KINDS)}; got {kind!r}")
        return cls(
            index=get("index", (int,), required=True),
            kind=kind,
            environment=get("environment", (str,), ""),
            gamma_before=_gammas(get("gamma_before", (dict,), required=True), f"{where}.gamma_before"),
            gamma_after=_gammas(get("gamma_after", (dict,), required=True), f"{where}.gamma_after"),
            time=get("time", (str,), ""),
            prompt=get("prompt", (str,)),
            marker=_marker(get("marker", (dict,)), f"{where}.marker"),
            note=get("note", (str,), ""),
            trial=get("trial", (dict,)),
            undone=get("undone", (bool,), False),
            undoes=get("undoes", (int,)),
            source=get("source", (str,)),
            updater_state=get("updater_state", (dict,)),
        )


def _gammas(value: Mapping, where: str) -> dict[str, float]:
    """A record of gammas: any value in (0, 1] is kept as written (older profiles
    could hold gammas below today's GAMMA_MIN)."""
    out = {}
    for t, g in value.items():
        if isinstance(g, bool) or not isinstance(g, (int, float)) or not (0 < g <= 1):
            raise HistoryError(f"field '{where}.{t}' must be a number in (0, 1]; got {g!r}")
        out[str(t)] = float(g)
    return out


def _marker(value: Mapping | None, where: str) -> dict[str, int] | None:
    if value is None:
        return None
    out = {}
    for t, s in value.items():
        if isinstance(s, bool) or s not in (-1, 0, 1):
            raise HistoryError(f"field '{where}.{t}' must be -1, 0 or +1; got {s!r}")
        out[str(t)] = int(s)
    return out


@dataclass(frozen=True)
class Change:
    """What one command did to theta: the history entry it made, and remarks."""

    entry: HistoryEntry
    notes: tuple[str, ...] = ()      # extra remarks (types added, kept, ...)

    @property
    def kind(self) -> str:
        return self.entry.kind

    @property
    def gamma_before(self) -> dict[str, float]:
        return self.entry.gamma_before

    @property
    def gamma_after(self) -> dict[str, float]:
        return self.entry.gamma_after

    @property
    def marker(self) -> dict[str, int] | None:
        return self.entry.marker

    @property
    def note(self) -> str:
        return self.entry.note

    @property
    def changed(self) -> bool:
        return self.entry.changed
