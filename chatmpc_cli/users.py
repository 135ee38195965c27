"""Simulated users H: hidden preferences about clearance, and what they say after a trial.

A simulated user has, per obstacle type, a band of minimum clearance it is
happy with, or no preference (indifferent).  Bands are feasible by
construction (:func:`draw_user`): a hidden theta* is drawn log-uniformly in
[GAMMA_MIN, 1] per type, the episode is run at theta*, and each band is
centred on the minimum clearance theta* gives that type, with a drawn
half-width, its lower edge clipped at 0 m (the margin's edge).  A theta* whose run misses the goal or softens the barrier is
drawn again.

After each trial the user looks at the minimum clearance per type.  If every
banded type is in its band (and the robot reached the goal) it is satisfied;
otherwise it says one sentence about the type furthest out of its band
(sometimes one sentence about the two furthest; never again about a type the
chat said is at its bound the way it wants, while it stays there), drawn from the phrase bank in
``prompts/users/`` (written apart from the interpreter's examples and never
used to train it), now and then with a typo, an off-topic sentence, or a
slip that asks for the opposite of what it wants.  Every draw comes from the
numpy Generator passed in, so a seeded user says the same things every time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Mapping, Sequence

import numpy as np

from .resources import data_path
from .theta import GAMMA_MAX, GAMMA_MIN


@dataclass(frozen=True)
class Behaviour:
    """How a simulated user talks; the rates are per sentence."""

    half_width: tuple[float, float] = (0.05, 0.2)   # band half-width drawn uniformly in this range, metres
    indifferent_rate: float = 0.2    # chance that the user has no preference about a type (one type always has)
    pair_rate: float = 0.2           # chance of one sentence about the two types furthest out, when two are
    typo_rate: float = 0.1           # chance of one typo in the sentence
    off_topic_rate: float = 0.03     # chance of a sentence about nothing at all
    wrong_rate: float = 0.02         # chance of asking for the opposite of what it wants
    max_draws: int = 30              # theta* draws before falling back to the environment's gamma0

    def to_dict(self) -> dict:
        return {k: list(v) if isinstance(v, tuple) else v for k, v in self.__dict__.items()}


@dataclass(frozen=True)
class Utterance:
    """One sentence of a simulated user: what it says, what the sentence means, what it wanted."""

    text: str
    marker: dict[str, int]       # the sentence's meaning: what a perfect interpreter reads
    wish: dict[str, int]         # what the user wanted (differs from marker for off-topic and wrong)
    kind: str                    # "one", "pair", "off topic" or "wrong"


@dataclass(frozen=True)
class SimulatedUser:
    index: int
    environment: str
    theta_star: dict[str, float]
    bands: dict[str, tuple[float, float] | None]     # type -> (low, high) metres, None = indifferent
    draws: int = 1                                   # theta* draws it took
    behaviour: Behaviour = field(default_factory=Behaviour)

    def misses(self, clearance: Mapping[str, float]) -> dict[str, float]:
        """How far out of its band each banded type is: negative when too close
        (wants further away), positive when too far; in-band types are left out."""
        out = {}
        for t, band in self.bands.items():
            if band is None or t not in clearance:
                continue
            c = float(clearance[t])
            if c < band[0]:
                out[t] = c - band[0]
            elif c > band[1]:
                out[t] = c - band[1]
        return out

    def satisfied(self, clearance: Mapping[str, float], reached_goal: bool = True) -> bool:
        return bool(reached_goal) and not self.misses(clearance)

    def wish(self, clearance: Mapping[str, float], reached_goal: bool = True) -> dict[str, int]:
        """The marker the user wants, per type out of band (-1 further away, +1 closer),
        furthest out first.  In band everywhere but short of the goal, it asks to pass
        closer to the type with the least room left below its band's top."""
        misses = self.misses(clearance)
        if not misses and not reached_goal:
            room = {t: b[1] - float(clearance[t]) for t, b in self.bands.items() if b is not None and t in clearance}
            return {min(room, key=room.get): +1} if room else {}
        order = sorted(misses, key=lambda t: -abs(misses[t]))
        return {t: (-1 if misses[t] < 0 else +1) for t in order}

    def says(self, clearance: Mapping[str, float], rng: np.random.Generator, bank: "PhraseBank",
             reached_goal: bool = True, at_bound: Mapping[str, int] | None = None) -> Utterance | None:
        """The user's sentence after a trial, or None when it is satisfied or has nothing left
        to ask.  ``at_bound`` holds the types the chat said cannot go further the way
        their marker asked (the outcome "at bound"): the user does not ask that again,
        it asks about the next type out of its band, or gives up."""
        wish = self.wish(clearance, reached_goal)
        wish = {t: s for t, s in wish.items() if (at_bound or {}).get(t) != s}
        if not wish:
            return None
        b = self.behaviour
        types = list(self.bands)
        zero = {t: 0 for t in types}
        if rng.random() < b.off_topic_rate:
            return Utterance(bank.pick(bank.off_topic, rng), zero, wish, "off topic")
        wrong = rng.random() < b.wrong_rate
        asked = list(wish.items())
        if len(asked) >= 2 and rng.random() < b.pair_rate:
            (ta, sa), (tb, sb) = asked[:2]
            if wrong:
                sa, sb = -sa, -sb
            text = bank.pair_sentence(ta, sa, tb, sb, rng)
            marker = {**zero, ta: sa, tb: sb}
            kind = "pair"
        else:
            t, s = asked[0]
            s = -s if wrong else s
            text = bank.pick(bank.away if s < 0 else bank.closer, rng).replace("{obj}", t)
            marker = {**zero, t: s}
            kind = "one"
        if rng.random() < b.typo_rate:
            text = typo(text, rng)
        return Utterance(text, marker, wish, "wrong" if wrong else kind)

    def to_dict(self) -> dict:
        return {
            "index": self.index,
            "environment": self.environment,
            "theta_star": {t: round(g, 6) for t, g in self.theta_star.items()},
            "bands": {t: None if b is None else [round(b[0], 6), round(b[1], 6)] for t, b in self.bands.items()},
            "draws": self.draws,
        }


@dataclass(frozen=True)
class PhraseBank:
    away: tuple[str, ...]
    closer: tuple[str, ...]
    pair: dict[tuple[int, int], tuple[str, ...]]
    off_topic: tuple[str, ...]

    @staticmethod
    def pick(lines: Sequence[str], rng: np.random.Generator) -> str:
        return lines[int(rng.integers(len(lines)))]

    def pair_sentence(self, ta: str, sa: int, tb: str, sb: int, rng: np.random.Generator) -> str:
        return self.pick(self.pair[(sa, sb)], rng).replace("{a}", ta).replace("{b}", tb)


def load_phrase_bank(folder: Path | None = None) -> PhraseBank:
    """Read ``prompts/users/`` (or ``folder``); ValueError naming file and line when malformed."""
    folder = Path(folder) if folder is not None else data_path("prompts") / "users"

    def lines(name: str) -> list[tuple[int, str]]:
        path = folder / name
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as exc:
            raise ValueError(f"{path}: cannot be read ({exc.strerror or exc})") from None
        return [(k, ln.strip()) for k, ln in enumerate(text.splitlines(), 1) if ln.strip() and not ln.startswith("#")]

    def single(name: str) -> tuple[str, ...]:
        out = []
        for k, line in lines(name):
            if line.count("{obj}") != 1:
                raise ValueError(f"{folder / name}: line {k} must hold {{obj}} exactly once")
            out.append(line)
        return tuple(out)

    pair: dict[tuple[int, int], list[str]] = {}
    for k, line in lines("pair.txt"):
        head, tab, sentence = line.partition("\t")
        try:
            sa, sb = (int(x) for x in head.split())
        except ValueError:
            sa = sb = 0
        if not tab or sa not in (-1, 1) or sb not in (-1, 1) or sentence.count("{a}") != 1 \
                or sentence.count("{b}") != 1:
            raise ValueError(f"{folder / 'pair.txt'}: line {k} must be 'MA MB<TAB>sentence with {{a}} and {{b}}'")
        pair.setdefault((sa, sb), []).append(sentence)
    missing = [m for m in ((-1, -1), (-1, 1), (1, -1), (1, 1)) if m not in pair]
    if missing:
        raise ValueError(f"{folder / 'pair.txt'}: no sentence for markers {missing[0][0]:+d} {missing[0][1]:+d}")
    off = tuple(line for _, line in lines("off_topic.txt"))
    return PhraseBank(single("away.txt"), single("closer.txt"), {m: tuple(v) for m, v in pair.items()}, off)


def typo(text: str, rng: np.random.Generator) -> str:
    """One typo in a word of four letters or more: two letters swapped, one dropped or one doubled."""
    words = text.split(" ")
    long = [k for k, w in enumerate(words) if sum(ch.isalpha() for ch in w) >= 4]
    if not long:
        return text
    k = long[int(rng.integers(len(long)))]
    w = words[k]
    letters = [i for i, ch in enumerate(w) if ch.isalpha()]
    i = letters[int(rng.integers(1, len(letters) - 1))]        # never the first letter
    kind = int(rng.integers(3))
    if kind == 0 and i + 1 < len(w) and w[i + 1].isalpha():
        w = w[:i] + w[i + 1] + w[i] + w[i + 2:]
    elif kind == 1:
        w = w[:i] + w[i + 1:]
    else:
        w = w[:i] + w[i] + w[i:]
    words[k] = w
    return " ".join(words)


# Runs one episode at theta for the user's environment: gamma -> (clearance by type, reached_goal, violations).
Probe = Callable[[Mapping[str, float]], tuple[Mapping[str, float], bool, int]]


def draw_theta(types: Sequence[str], rng: np.random.Generator) -> dict[str, float]:
    """theta* log-uniform in [GAMMA_MIN, GAMMA_MAX] per type."""
    lo, hi = math.log(GAMMA_MIN), math.log(GAMMA_MAX)
    return {t: float(min(max(math.exp(rng.uniform(lo, hi)), GAMMA_MIN), GAMMA_MAX)) for t in types}


def draw_user(index: int, environment: str, types: Sequence[str], gamma0: Mapping[str, float], probe: Probe,
              rng: np.random.Generator, behaviour: Behaviour = Behaviour()) -> SimulatedUser:
    """A user whose bands theta* meets: theta* drawn until its run reaches the goal with no
    barrier violation (gamma0 after ``max_draws`` failures), bands centred on its clearances.
    A type the user is indifferent to keeps its gamma0 in theta*: the user never asks about
    it, so the bands must be reachable with it where it starts."""
    indifferent = {t: rng.random() < behaviour.indifferent_rate for t in types}
    if all(indifferent.values()):
        indifferent[types[int(rng.integers(len(types)))]] = False
    start = {t: float(gamma0[t]) for t in types}
    theta, clearance, draws = None, None, 0
    for draws in range(1, behaviour.max_draws + 1):
        drawn = draw_theta(types, rng)
        candidate = {t: start[t] if indifferent[t] else drawn[t] for t in types}
        c, reached, violations = probe(candidate)
        if reached and violations == 0:
            theta, clearance = candidate, c
            break
    if theta is None:
        theta = start
        clearance, _, _ = probe(theta)
    bands = {}
    for t in types:
        width = float(rng.uniform(*behaviour.half_width))
        centre = float(clearance[t])
        low = max(centre - width, min(centre, 0.0))     # no clearance below 0 m: the margin is the edge
        bands[t] = None if indifferent[t] else (low, centre + width)
    return SimulatedUser(index, environment, theta, bands, draws, behaviour)
