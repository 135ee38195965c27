"""The clearance plot: for each obstacle type, the distance to the nearest of its margins over time, every trial.

Trials have the colours and line styles of the map; the legend below names
each trial with its gammas and its prompt.  One panel per type (the nearest
obstacle of that type at each instant), at most MAX_PANELS of them: the types
that came closest are shown, and the caption says how many are left out.
"""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np

from . import drawing
from .drawing import TrialDrawing
from .environment import Environment
from .render import FONT, MISSED, _pyplot, env_title, save, style_of, trials_legend

MAX_PANELS = 8


def per_type(env: Environment, d: TrialDrawing) -> dict[str, np.ndarray]:
    """Clearance to the nearest obstacle of each type, per instant."""
    out = {}
    for t in env.types:
        columns = [j for j, o in enumerate(env.obstacles) if o.type == t]
        out[t] = np.min(d.clearance[:, columns], axis=1) if d.clearance.size else np.zeros(0)
    return out


def panels(env: Environment, drawings: Sequence[TrialDrawing]) -> list[str]:
    """The types to draw: all when few, else the MAX_PANELS that came closest in any trial."""
    if len(env.types) <= MAX_PANELS:
        return list(env.types)
    closest = {t: np.inf for t in env.types}
    for d in drawings:
        for t, c in per_type(env, d).items():
            if c.size:
                closest[t] = min(closest[t], float(np.nanmin(c)))
    return sorted(env.types, key=lambda t: closest[t])[:MAX_PANELS]


def plot_clearance(env: Environment, drawings: Sequence[TrialDrawing], path: Path) -> Path:
    plt = _pyplot()
    fig = clearance_figure(env, drawings)
    try:
        return save(fig, path, drawings)
    finally:
        plt.close(fig)


def clearance_figure(env: Environment, drawings: Sequence[TrialDrawing]):
    """The clearance plot as a matplotlib figure (the caller closes it)."""
    plt = _pyplot()
    types = panels(env, drawings)
    height = 1.6 * len(types) + 0.9
    fig, axes = plt.subplots(len(types), 1, figsize=(6.4, height), sharex=True, squeeze=False)
    fig.subplots_adjust(top=1 - 0.75 / height, hspace=0.45)
    curves = [per_type(env, d) for d in drawings]
    shades = drawing.colours(drawings)
    handles = []
    for ax, t in zip(axes[:, 0], types):
        handles = _panel(ax, env, t, drawings, curves, shades, env.controller.dt)
    axes[-1, 0].set_xlabel("time [s]")
    left_out = len(env.types) - len(types)
    title = f"{env_title(env.name)}: clearance to each obstacle type (distance minus margin)"
    if left_out:
        title += f"\nthe {len(types)} types that came closest; {left_out} more not shown"
    fig.suptitle(title, fontsize=9)
    older = drawing.older_summary(drawings)
    if older:
        from matplotlib.lines import Line2D

        handles.insert(0, Line2D([], [], color=drawing.OLD_TRIAL, lw=1.0, label=older))
    trials_legend(fig, axes[-1, 0], handles)
    return fig


def _panel(ax, env, t, drawings, curves, shades, dt) -> list:
    handles, n = [], len(drawings)
    for i, (d, c, colour, text) in enumerate(zip(drawings, curves, shades, drawing.legend_texts(drawings))):
        s = style_of(i, n)
        times = np.arange(len(c[t])) * dt
        line, = ax.plot(times, np.clip(c[t], -1e9, 1e9), "-", color=colour, lw=s["lw"], alpha=s["alpha"],
                        zorder=s["zorder"], label=text)
        if i >= n - drawing.COLOURED_TRIALS:
            handles.append(line)
        if d.softened:
            k = np.array(d.softened, dtype=int)
            ax.plot(times[k], np.clip(c[t][k], -1e9, 1e9), "o", mfc="none", mec=MISSED, ms=5, zorder=9)
    ax.axhline(0.0, color="#aa0000", lw=1.0, ls="--")
    count = sum(1 for o in env.obstacles if o.type == t)
    where = f"{count} obstacles, the nearest" if count > 1 else \
        "at ({:g}, {:g})".format(*next(o.position for o in env.obstacles if o.type == t))
    ax.set_title(f"{drawing.short(t)} ({where})", fontsize=FONT + 1, loc="left")
    ax.set_ylabel("clearance [m]", fontsize=FONT)
    ax.grid(True, alpha=0.3)
    return handles
