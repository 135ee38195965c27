"""A small map of the trials drawn in the terminal after each chat turn (plotext, braille dots).

It shows what the PNG map shows, at a glance and on any terminal, remote ones
included: the obstacles' margin circles, start and goal, the current trial
and the two before it (older ones would only blur the small picture).
Braille cells hold 2 x 4 dots, about square on a usual terminal font, so one
metre is as long across as it is up.  Returns text; the chat prints it.
"""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from . import drawing
from .drawing import TrialDrawing
from .environment import Environment

SHOWN_TRIALS = 3
MAX_CIRCLES = 200
HEIGHT = 12            # rows of the plotting area


def _rgb(colour: str) -> tuple[int, int, int]:
    return tuple(int(colour[i:i + 2], 16) for i in (1, 3, 5))


def _circle(x: float, y: float, r: float, n: int = 28) -> tuple[list[float], list[float]]:
    a = np.linspace(0.0, 2 * math.pi, n + 1)
    return list(x + r * np.cos(a)), list(y + r * np.sin(a))


def _view(env: Environment, drawings: Sequence[TrialDrawing]) -> tuple[np.ndarray, float]:
    """Centre and half side of a square view holding the room and the trials shown."""
    points = [env.start[:2], env.goal] + [o.position for o in env.obstacles[:MAX_CIRCLES]]
    stacked = np.vstack([np.array(points, dtype=float)] + [d.positions for d in drawings])
    extent = drawing.finite_extent(np.clip(stacked, -1e9, 1e9))
    lo, hi = extent if extent else (np.zeros(2), np.ones(2))
    return 0.5 * (lo + hi), 0.5 * max(float(np.max(hi - lo)), 1e-6) * 1.1 + 0.3


def render(env: Environment, drawings: Sequence[TrialDrawing], width: int = 80, colour: bool = True) -> str:
    """The map as text for a terminal ``width`` columns wide (ANSI colours unless ``colour`` is False)."""
    from .lazy import import_plotext

    plotext = import_plotext()
    shown = list(drawings[-SHOWN_TRIALS:])
    centre, half = _view(env, shown)
    plot_height = HEIGHT
    plot_width = min(max(2 * plot_height, 20), max(width - 12, 20))   # braille: 2 dots across, 4 up
    figure = plotext.figure
    figure.clear()
    figure.theme("simple")
    figure.plot_size(plot_width + 10, plot_height + 4)
    figure.canvas("default")
    figure.legend(False)
    for ruler, c in ((figure.ruler("x"), centre[0]), (figure.ruler("y"), centre[1])):
        ruler.lim(c - half, c + half)
    colours = {t: drawing.type_line_colour(i) for i, t in enumerate(env.types)}
    for o in env.obstacles[:MAX_CIRCLES]:
        xs, ys = _circle(o.position[0], o.position[1], o.margin)
        figure.draw(figure.signal(xs, ys, marker=_marker(colours[o.type], colour)).lines(True))
    for i, d in enumerate(shown):
        current = i == len(shown) - 1
        tint = drawing.trial_colour(d.number) if current or colour else drawing.OLD_TRIAL
        p = np.clip(d.positions, -1e9, 1e9)
        figure.draw(figure.signal(list(p[:, 0]), list(p[:, 1]), marker=_marker(tint, colour)).lines(True))
    figure.draw(figure.text(env.start[0], env.start[1], "S"))
    figure.draw(figure.text(env.goal[0], env.goal[1], "G"))
    text = figure.build().string(colorless=not colour)
    return text.rstrip("\n") + "\n" + key(env, shown, colour)


def _marker(colour: str, coloured: bool):
    from .lazy import import_plotext

    plotext = import_plotext()
    if not coloured:
        return "braille"
    return plotext.marker("braille", plotext.pixel(foreground=_rgb(colour)))


def key(env: Environment, shown: Sequence[TrialDrawing], colour: bool = True) -> str:
    """One line naming what the preview shows: the trials, S and G, and how many types."""
    parts = []
    for i, d in enumerate(shown):
        name = d.name + (" (now)" if i == len(shown) - 1 else "")
        parts.append(_paint("━━", drawing.trial_colour(d.number), colour) + " " + name)
    types = ", ".join(drawing.short(t, 16) for t in env.types[:6]) + (" ..." if len(env.types) > 6 else "")
    return "   ".join(parts) + f"   S start, G goal; circles: {types}"


def _paint(text: str, colour: str, coloured: bool) -> str:
    if not coloured:
        return text
    r, g, b = _rgb(colour)
    return f"\x1b[38;2;{r};{g};{b}m{text}\x1b[0m"
