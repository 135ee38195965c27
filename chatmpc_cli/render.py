"""Pictures: the map of the room with the trials driven in it (the clearance plot is in ``render_clearance.py``).

The map stays readable as trials pile up: the current trial is drawn on top,
thick and outlined, earlier ones thinner and lighter, the oldest in grey; a
trial whose path equals an earlier one's says so in the legend; a missed goal
(×) and softened barrier steps (○) are marked on the map and in the legend.
The legends sit below the map and wrap, so they never squeeze it; how much is
drawn is bounded whatever the environment file holds (names and labels are
capped and summarized).
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Sequence

import numpy as np

from . import drawing
from .drawing import TrialDrawing
from .environment import Environment

DPI = 130
MISSED = "#d00000"
FONT = 8


# type names in any script: DejaVu Sans first, then wider fonts where installed, and last
# matplotlib's own Last Resort font, whose placeholder glyphs cover every code point
FONTS = ("DejaVu Sans", "Noto Sans", "Noto Sans CJK JP", "Noto Sans CJK SC", "Droid Sans Fallback",
         "WenQuanYi Zen Hei", "Arial Unicode MS", "Last Resort High-Efficiency")


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    _fonts(matplotlib)
    return plt


@lru_cache(maxsize=1)
def _fonts(matplotlib) -> None:
    """Text in any script is drawn: the installed fonts of FONTS as matplotlib's fallback
    list.  Without the Last Resort font (matplotlib before 3.10) a missing glyph is drawn
    as a box, without the four warnings per glyph and drawing matplotlib would give.  Once
    per process (the font list is read once)."""
    import warnings

    from matplotlib import font_manager

    installed = {f.name for f in font_manager.fontManager.ttflist}
    matplotlib.rcParams["font.family"] = [f for f in FONTS if f in installed] or ["sans-serif"]
    if FONTS[-1] not in installed:
        warnings.filterwarnings("ignore", message=r"Glyph \d+ .*missing from font")


def env_title(name: str) -> str:
    """"Living room" as it is; a bare letter reads better as "Environment A"."""
    from .terminal import plain

    name = plain(name, 60)
    return f"Environment {name}" if len(name) <= 2 else name


def as_written(fig) -> None:
    """Every text of ``fig`` is drawn as written: a '$' in a type name or prompt is not
    mathtext.  Called before anything draws the figure (saving, measuring a legend)."""
    from matplotlib.text import Text

    for text in fig.findobj(Text):
        text.set_parse_math(False)


def save(fig, path: Path, drawings: Sequence[TrialDrawing]) -> Path:
    """Write atomically (a reader never sees half a picture); the PNG says which trials it shows.
    Every text is drawn as written (:func:`as_written`)."""
    from .files import write_atomic

    as_written(fig)
    shown = ",".join(str(d.number) for d in drawings)
    meta = {"Software": "chatmpc", "Description": f"trials: {shown}"}
    return write_atomic(Path(path), lambda f: fig.savefig(f, dpi=DPI, bbox_inches="tight", format="png",
                                                          metadata=meta), durable=False)


def style_of(i: int, n: int) -> dict:
    """Line style of the i-th of n trials: the last one current, the newest few coloured, the rest grey."""
    if i == n - 1:
        return {"lw": 2.6, "alpha": 1.0, "zorder": 7, "ms": 3.5}
    if i >= n - drawing.COLOURED_TRIALS:
        return {"lw": 1.4, "alpha": 0.55, "zorder": 5, "ms": 2.0}
    return {"lw": 1.0, "alpha": 0.8, "zorder": 4, "ms": 0.0}


def plot_map(env: Environment, drawings: Sequence[TrialDrawing], path: Path, title: str | None = None) -> Path:
    """Obstacles as margin circles named by type, start and goal, and every trial's path."""
    plt = _pyplot()
    fig = map_figure(env, drawings, title)
    try:
        return save(fig, path, drawings)
    finally:
        plt.close(fig)


def map_figure(env: Environment, drawings: Sequence[TrialDrawing], title: str | None = None):
    """The map as a matplotlib figure (the caller closes it)."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 5.6))
    type_handles = _obstacles(ax, env)
    trial_handles = _trials(ax, drawings)
    furniture = _start_and_goal(ax, env)
    _limits(ax, env, drawings)
    ax.set_aspect("equal", adjustable="box")
    ax.grid(True, alpha=0.3)
    ax.set_xlabel("x₁ [m]")
    ax.set_ylabel("x₂ [m]")
    ax.set_title(title or env_title(env.name))
    _legends(fig, ax, trial_handles, furniture + type_handles)
    return fig


def _obstacles(ax, env: Environment) -> list:
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle, Patch

    colour = {t: drawing.type_colour(i) for i, t in enumerate(env.types)}
    circles = [Circle(o.position, o.margin) for o in env.obstacles]
    ax.add_collection(PatchCollection(circles, facecolors=[colour[o.type] for o in env.obstacles],
                                      edgecolors="#555555", linewidths=1.0, alpha=0.9, zorder=2))
    if len(env.obstacles) <= drawing.MAX_LABELS:
        centres = np.array([o.position for o in env.obstacles], dtype=float)
        ax.plot(centres[:, 0], centres[:, 1], "+", color="#555555", ms=5, zorder=3)
        for o in env.obstacles:
            _label(ax, o)
    handles = []
    for t in env.types[: drawing.MAX_LEGEND_TYPES]:
        mine = [o for o in env.obstacles if o.type == t]
        margins = sorted({o.margin for o in mine})
        what = f"margin {margins[0]:g}" if len(margins) == 1 else f"margins {margins[0]:g}–{margins[-1]:g}"
        count = f"{len(mine)} obstacles, " if len(mine) > 1 else ""
        handles.append(Patch(facecolor=colour[t], edgecolor="#555555", label=f"{drawing.short(t, 20)} ({count}{what})"))
    more = len(env.types) - drawing.MAX_LEGEND_TYPES
    if more > 0:
        handles.append(Patch(facecolor="white", edgecolor="white", label=f"… and {more} more types"))
    return handles


def _label(ax, o) -> None:
    """The type's name just above its circle, off the circle's edge."""
    text = ax.annotate(drawing.short(o.type), (o.position[0], o.position[1] + o.margin), xytext=(0, 3),
                       textcoords="offset points", ha="center", va="bottom", fontsize=FONT, weight="bold",
                       color="#222222", zorder=9, annotation_clip=True,
                       bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.75})
    text.set_in_layout(False)


def _trials(ax, drawings: Sequence[TrialDrawing]) -> list:
    from matplotlib import patheffects
    from matplotlib.lines import Line2D

    handles, n = [], len(drawings)
    shades = drawing.colours(drawings)
    older = drawing.older_summary(drawings)
    if older:
        handles.append(Line2D([], [], color=drawing.OLD_TRIAL, lw=1.0, label=older))
    missed = softened = False
    for i, (d, colour, text) in enumerate(zip(drawings, shades, drawing.legend_texts(drawings))):
        s = style_of(i, n)
        p = _clip(d.positions)
        effects = [patheffects.withStroke(linewidth=s["lw"] + 2.2, foreground="white")] if i == n - 1 else None
        line, = ax.plot(p[:, 0], p[:, 1], "-", color=colour, lw=s["lw"], alpha=s["alpha"], zorder=s["zorder"],
                        marker="o" if s["ms"] else None, ms=s["ms"], path_effects=effects,
                        label=text)
        if i >= n - drawing.COLOURED_TRIALS:
            handles.append(line)
        if not d.reached_goal:
            ax.plot(*p[-1], marker="x", color=MISSED, ms=10, mew=2.4, zorder=10)
            missed = True
        if d.softened:
            k = np.array(d.softened, dtype=int)
            ax.plot(p[k, 0], p[k, 1], "o", mfc="none", mec=MISSED, ms=7, mew=1.4, zorder=10)
            softened = True
    if missed:
        handles.append(Line2D([], [], ls="none", marker="x", color=MISSED, ms=8, mew=2.2, label="goal not reached"))
    if softened:
        handles.append(Line2D([], [], ls="none", marker="o", mfc="none", mec=MISSED, ms=7, mew=1.4,
                              label="barrier softened (no safe input at that step)"))
    return handles


def _start_and_goal(ax, env: Environment) -> list:
    from matplotlib.patches import Circle

    start, = ax.plot(*env.start[:2], marker="s", color="black", ms=8, ls="none", label="start", zorder=11)
    goal, = ax.plot(*env.goal, marker="*", color="gold", mec="black", ms=15, ls="none", zorder=11,
                    label=f"goal (within {env.controller.goal_tolerance:.3g} m)")
    tol = env.controller.goal_tolerance
    span = _span(env)
    if np.isfinite(tol) and tol <= 10 * span:
        ax.add_patch(Circle(env.goal, tol, fill=False, ls=":", color="#777777", zorder=1))
    return [start, goal]


def _span(env: Environment) -> float:
    corners = [env.start[:2], env.goal] + [o.position for o in env.obstacles]
    extent = drawing.finite_extent(np.array(corners, dtype=float))
    return float(max(np.max(extent[1] - extent[0]), 1.0)) if extent else 1.0


LIMIT = 1e9        # coordinates beyond this are drawn at it: the picture stays bounded


def _clip(points: np.ndarray) -> np.ndarray:
    return np.clip(np.nan_to_num(np.asarray(points, dtype=float), nan=0.0), -LIMIT, LIMIT)


def _limits(ax, env: Environment, drawings: Sequence[TrialDrawing]) -> None:
    pts = [np.array(env.start[:2]), np.array(env.goal)]
    for o in env.obstacles:
        pts += [np.array(o.position) - o.margin, np.array(o.position) + o.margin]
    pts = np.vstack([np.array(pts, dtype=float)] + [d.positions for d in drawings])
    extent = drawing.finite_extent(_clip(pts))
    lo, hi = extent if extent else (np.zeros(2), np.ones(2))
    half = 0.5 * max(float(np.max(hi - lo)), 1e-9) * 1.06 + 0.3     # a square view: the map keeps its size
    centre = 0.5 * (lo + hi)
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)


BELOW_AXES = 42      # points from the bottom of the axes to below its tick labels and x label


def trials_legend(fig, ax, handles: list):
    """The trials, in one column of wrapped entries, below the axes and its x label."""
    from matplotlib.transforms import offset_copy

    legend = ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(-0.12, 0.0), fontsize=FONT,
                       bbox_transform=offset_copy(ax.transAxes, fig, y=-BELOW_AXES, units="points"),
                       frameon=False, title="Trials", title_fontsize=FONT, alignment="left",
                       borderaxespad=0.0, handlelength=2.4)
    return legend


def _legends(fig, ax, trials: list, room: list) -> None:
    """Trials below the map, then the room's items (start, goal, types) in three columns below them."""
    top = 0.0
    if trials:
        legend = trials_legend(fig, ax, trials)
        ax.add_artist(legend)                      # kept when the next legend is made ...
        legend.set_clip_on(False)                  # ... and, outside the axes, not clipped away
        as_written(fig)
        fig.draw_without_rendering()               # where the trials' legend ends
        top = legend.get_window_extent().transformed(ax.transAxes.inverted()).y0 - 0.02
    from matplotlib.transforms import offset_copy

    ax.legend(handles=room, loc="upper left", bbox_to_anchor=(-0.12, top), fontsize=FONT,
              bbox_transform=offset_copy(ax.transAxes, fig, y=0 if trials else -BELOW_AXES, units="points"),
              frameon=False, ncols=3, borderaxespad=0.0, columnspacing=1.2, handlelength=1.6)
