"""What f_int returns: the reading of a prompt, how sure it is, the other readings, and the question to ask."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Mapping, Sequence

CONFIDENCE_THRESHOLD = 0.6   # a reading less likely than this is asked about
MARGIN_THRESHOLD = 0.2       # so is one whose runner-up is within this of it

_DIRECTION = {-1: "keep further away", +1: "may come closer"}
_ASK = {-1: "keep further from the {}", +1: "come closer to the {}"}


@dataclass(frozen=True)
class Clause:
    """One piece of the prompt about some types, as classified."""

    text: str
    types: tuple[str, ...]
    label: str = "none"
    confidence: float = 0.0


@dataclass(frozen=True)
class Reading:
    """A marker the prompt may mean, with its confidence (0..1)."""

    marker: Mapping[str, int]
    confidence: float

    def as_dict(self) -> dict:
        return {"marker": dict(self.marker), "confidence": round(self.confidence, 4)}


@dataclass(frozen=True)
class Intent:
    """Output of f_int: the update marker, a note explaining it, and how sure it is.

    ``question`` is None when the reading is confident; otherwise it is one line
    stating the reading that would be applied ("Keep further from the aquarium?"),
    to be confirmed before it is.
    """

    prompt: str
    marker: Mapping[str, int]
    note: str
    clauses: tuple[Clause, ...] = ()
    confidence: float = 1.0
    alternatives: tuple[Reading, ...] = ()
    question: str | None = None

    @property
    def confident(self) -> bool:
        return self.question is None


@dataclass(frozen=True)
class Interpretation:
    """One step of the personalization loop: marker and theta before/after.

    ``gamma_after`` is theta with the reading applied; when ``question`` is set
    the reading waits for a yes (see ``Session.prompt``) and :meth:`unapplied`
    gives the record of not applying it.
    """

    prompt: str
    marker: Mapping[str, int]
    gamma_before: Mapping[str, float]
    gamma_after: Mapping[str, float]
    note: str
    confidence: float = 1.0
    alternatives: tuple[Reading, ...] = ()
    question: str | None = None
    state: Mapping = field(default_factory=dict)           # the updater's state after this step
    state_before: Mapping = field(default_factory=dict)    # and before it

    def unapplied(self, reason: str) -> "Interpretation":
        """The reading not applied: theta and the updater's state unchanged, the marker all
        zeros, the reason in the note."""
        return replace(self, marker={t: 0 for t in self.marker}, gamma_after=dict(self.gamma_before),
                       note=f"{self.note}; not applied: {reason}", state=dict(self.state_before))

    def as_dict(self) -> dict:
        return {
            "prompt": self.prompt,
            "marker": dict(self.marker),
            "gamma_before": dict(self.gamma_before),
            "gamma_after": dict(self.gamma_after),
            "note": self.note,
            "confidence": round(self.confidence, 4),
            "alternatives": [a.as_dict() for a in self.alternatives],
            "question": self.question,
            **({"updater_state": {t: s.to_dict() for t, s in self.state.items()}} if self.state else {}),
        }


def below(value: float, limit: float) -> str:
    """``value < limit`` with the limit as set and as many decimals as it takes to tell
    them apart (never "0.50 < 0.50")."""
    shown = f"{limit:g}"
    digits = max(2, len(shown.partition(".")[2]))
    for d in range(digits, 8):
        text = f"{value:.{d}f}"
        if float(text) != limit:
            return f"{text} < {limit:.{max(d, digits)}f}" if d > digits else f"{text} < {limit:.{digits}f}"
    return f"{value!r} < {limit!r}"


def question(marker: Mapping[str, int], written: Mapping[str, str]) -> str | None:
    """One line asking to apply the marker; ``written`` maps a type to the user's word for it."""
    parts = []
    for t, s in marker.items():
        if s:
            name = f"{t} (your '{written[t]}')" if t in written else t
            parts.append(_ASK[s].format(name))
    if not parts:
        return None
    text = parts[0] if len(parts) == 1 else ", ".join(parts[:-1]) + " and " + parts[-1]
    return text[0].upper() + text[1:] + "?"


def alternatives(types: Sequence[str], choices: Sequence[tuple[tuple[str, ...], dict[int, float]]],
                 chosen: Mapping[str, int], limit: int = 4) -> tuple[Reading, ...]:
    """Other readings: each clause's other classes in turn, the rest as chosen.
    ``choices`` holds, per clause, its types and the probability of each marker value."""
    out: dict[tuple, float] = {}
    best = [max(p.values()) for _, p in choices]
    for i, (unit_types, probs) in enumerate(choices):
        rest = min((b for j, b in enumerate(best) if j != i), default=1.0)
        for s, p in probs.items():
            marker = dict(chosen)
            for t in unit_types:
                marker[t] = s
            if marker == dict(chosen) or p < 0.02:
                continue
            key = tuple(marker[t] for t in types)
            out[key] = max(out.get(key, 0.0), min(p, rest))
    ranked = sorted(out.items(), key=lambda kv: -kv[1])[:limit]
    return tuple(Reading(dict(zip(types, key)), conf) for key, conf in ranked)


def direction(s: int) -> str:
    return _DIRECTION[s]
