"""What a picture shows of a trial, its colours and its legend text; no plotting library here.

A :class:`TrialDrawing` is the small, picklable record of one trial that the
pictures (``render.py``, ``render_clearance.py``), the picture worker and the
terminal preview draw from: positions, clearance per obstacle, where the goal
was missed or the barrier softened, and the words of its legend entry.

Colours are chosen so that they stay distinct for any number of trials and
types: hues step around the colour circle by the golden angle, so no two are
ever the same and neighbours are far apart; the lightness is fixed so that
every trial line reads on white and every obstacle fill stays pale.
"""

from __future__ import annotations

import math
import textwrap
from dataclasses import dataclass
from typing import Sequence

import numpy as np

GOLDEN = 0.6180339887498949
COLOURED_TRIALS = 8          # the newest trials in colour; older ones in grey
OLD_TRIAL = "#b0b0b0"
MAX_LEGEND_TYPES = 12        # obstacle types listed in a legend; the rest summarized
MAX_LABELS = 40              # obstacles named on the map; beyond, the legend only
MAX_GAMMAS_SHOWN = 6         # gammas written in a legend entry
MAX_PROMPT_SHOWN = 160       # characters of a prompt in a legend entry
LEGEND_WIDTH = 78            # characters per legend line


@dataclass(frozen=True)
class TrialDrawing:
    """One trial as the pictures draw it."""

    number: int                       # Trial 1, 2, ... (0 for a one-shot run)
    name: str                         # "Trial 3", or the run's gammas
    gamma: dict[str, float]
    prompt: str | None
    positions: np.ndarray             # (K+1, 2)
    clearance: np.ndarray             # (K+1, obstacles): distance minus margin
    reached_goal: bool
    softened: tuple[int, ...]         # steps whose barrier rows were softened (k = 1..K)
    same_as: int | None = None        # an earlier trial with the very same path

    @property
    def steps(self) -> int:
        return len(self.positions) - 1


def short(name: str, limit: int = 24) -> str:
    """A type name as pictures show it: control characters visible, at most ``limit`` characters."""
    from .terminal import plain

    return plain(name, limit)


def gamma_text(gamma: dict[str, float], limit: int = MAX_GAMMAS_SHOWN) -> str:
    """``γ vase 0.2, toy 0.4`` (the first ``limit`` types, then how many more)."""
    items = [f"{short(t)} {g:.3g}" for t, g in list(gamma.items())[:limit]]
    more = len(gamma) - limit
    if more > 0:
        items.append(f"+{more} more")
    return "γ " + ", ".join(items)


def run_name(gamma: dict[str, float]) -> str:
    """A one-shot run is named by its gammas, not "Trial 1"."""
    return gamma_text(gamma)


SAME_PATH = 1e-6             # metres: paths closer than this hide each other on any picture


def same_path(a: np.ndarray, b: np.ndarray) -> bool:
    return a.shape == b.shape and bool(np.all(np.abs(a - b) <= SAME_PATH))


def mark_identical(drawings: Sequence[TrialDrawing]) -> list[TrialDrawing]:
    """Each drawing whose path is an earlier one's (within SAME_PATH) says which (``same_as``)."""
    from dataclasses import replace

    out: list[TrialDrawing] = []
    for d in drawings:
        twin = next((e for e in out if e.same_as is None and same_path(e.positions, d.positions)), None)
        out.append(replace(d, same_as=twin.number if twin is not None and twin.number else None))
    return out


def gamma_change(before: dict[str, float] | None, after: dict[str, float]) -> str:
    """What a legend says of a trial's gammas: all of them when there are few (or nothing to
    compare with), else only those that changed since the trial before."""
    if before is None or len(after) <= 3:
        return gamma_text(after)
    changed = [f"{short(t)} {before[t]:.3g} → {g:.3g}" for t, g in after.items() if t in before and before[t] != g]
    if not changed:
        return "γ unchanged"
    more = len(changed) - MAX_GAMMAS_SHOWN
    return "γ " + ", ".join(changed[:MAX_GAMMAS_SHOWN]) + (f", +{more} more" if more > 0 else "")


def legend_texts(drawings: Sequence[TrialDrawing], width: int = LEGEND_WIDTH) -> list[str]:
    """The legend entry of every trial, wrapped to ``width``: name, gammas, what went wrong, prompt."""
    out = []
    for i, d in enumerate(drawings):
        head = d.name + (f" = Trial {d.same_as}" if d.same_as is not None else "")
        parts = [head]
        if d.number:
            parts.append(gamma_change(drawings[i - 1].gamma if i else None, d.gamma))
        if not d.reached_goal:
            parts.append("goal not reached")
        if d.softened:
            parts.append(f"barrier softened at {len(d.softened)} step{'s' if len(d.softened) != 1 else ''}")
        text = " · ".join(parts)
        if d.prompt:
            from .terminal import plain

            text += f" · “{plain(d.prompt, MAX_PROMPT_SHOWN)}”"
        out.append(textwrap.fill(text, width=width, subsequent_indent="   ", break_long_words=True))
    return out


def oklch(lightness: float, chroma: float, hue: float) -> str:
    """An sRGB colour from OKLCH (perceptual lightness, chroma, hue in turns), clipped into the gamut."""
    a, b = chroma * math.cos(2 * math.pi * hue), chroma * math.sin(2 * math.pi * hue)
    l_ = (lightness + 0.3963377774 * a + 0.2158037573 * b) ** 3
    m_ = (lightness - 0.1055613458 * a - 0.0638541728 * b) ** 3
    s_ = (lightness - 0.0894841775 * a - 1.2914855480 * b) ** 3
    linear = (4.0767416621 * l_ - 3.3077115913 * m_ + 0.2309699292 * s_,
              -1.2684380046 * l_ + 2.6097574011 * m_ - 0.3413193965 * s_,
              -0.0041960863 * l_ - 0.7034186147 * m_ + 1.7076147010 * s_)

    def encode(c: float) -> int:
        c = min(max(c, 0.0), 1.0)
        c = 12.92 * c if c <= 0.0031308 else 1.055 * c ** (1 / 2.4) - 0.055
        return round(255 * c)

    return "#{:02x}{:02x}{:02x}".format(*(encode(c) for c in linear))


def trial_colour(number: int) -> str:
    """A trial's colour, the same in every picture of the session: hues a golden angle apart (no
    two the same), and odd and even trials a little darker and lighter, so that the trials five
    apart, whose hues come closest among those drawn in colour together, still differ."""
    n = max(number, 1)
    return oklch(0.52 if n % 2 else 0.62, 0.16, 0.70 + (n - 1) * GOLDEN)


def type_colour(index: int) -> str:
    """An obstacle type's fill: pale, and distinct from its neighbours in the list of types."""
    return oklch(0.86, 0.07, 0.12 + index * GOLDEN)


def type_line_colour(index: int) -> str:
    """An obstacle type's colour for outlines (the terminal preview): the fill's hue, darker."""
    return oklch(0.66, 0.12, 0.12 + index * GOLDEN)


def colours(drawings: Sequence[TrialDrawing]) -> list[str]:
    """The newest COLOURED_TRIALS trials in their colour, older ones in grey."""
    n = len(drawings)
    return [trial_colour(d.number) if i >= n - COLOURED_TRIALS else OLD_TRIAL for i, d in enumerate(drawings)]


def older_summary(drawings: Sequence[TrialDrawing]) -> str | None:
    """The legend entry standing for the trials drawn in grey, or None when there are none."""
    old = list(drawings[: max(0, len(drawings) - COLOURED_TRIALS)])
    if not old:
        return None
    first, last = old[0].number, old[-1].number
    return f"Trial {first} (earlier, in grey)" if len(old) == 1 else f"Trials {first}–{last} (earlier, in grey)"


def finite_extent(points: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """Lower and upper corner of the finite points (N, 2), or None when there are none."""
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    points = points[np.all(np.isfinite(points), axis=1)]
    if not len(points):
        return None
    return points.min(axis=0), points.max(axis=0)
