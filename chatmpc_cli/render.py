"""Pictures: the map with the trials driven on it, and the clearance over time."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np

from .environment import Environment
from .episode import Episode

# Trials in distinct colours; obstacle types in muted fills.
TRIAL_COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2"]
TYPE_COLORS = ["#f4a582", "#92c5de", "#b8e186", "#fdb863", "#c2a5cf", "#bababa"]


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig, path: Path) -> Path:
    """Write atomically: a reader never sees a half-written picture.  Every text is
    drawn as written: a '$' in a type name or prompt is not mathtext."""
    from matplotlib.text import Text

    from .files import write_atomic

    for text in fig.findobj(Text):
        text.set_parse_math(False)

    return write_atomic(
        Path(path), lambda f: fig.savefig(f, dpi=130, bbox_inches="tight", format="png"), durable=False
    )


def trial_label(index: int, episode: Episode, prompt: str | None = None) -> str:
    gammas = ", ".join(f"γ_{t}={g:.3g}" for t, g in episode.gamma.items())
    label = f"Trial {index} ({gammas})"
    if prompt:
        short = prompt if len(prompt) <= 40 else prompt[:37] + "..."
        label += f"\n  “{short}”"
    return label


def plot_map(
    env: Environment,
    episodes: Sequence[Episode],
    path: Path,
    labels: Sequence[str] | None = None,
    title: str | None = None,
) -> Path:
    """Obstacles as margin circles named by type, start and goal, each trial's path."""
    plt = _pyplot()
    from matplotlib.patches import Circle

    labels = list(labels) if labels else [trial_label(i + 1, e) for i, e in enumerate(episodes)]
    fig, ax = plt.subplots(figsize=(6.4, 6.0))
    type_color = {t: TYPE_COLORS[i % len(TYPE_COLORS)] for i, t in enumerate(env.types)}
    shown_types = set()
    for o in env.obstacles:
        color = type_color[o.type]
        ax.add_patch(
            Circle(o.position, o.margin, facecolor=color, edgecolor="#444444", lw=1.2, alpha=0.85,
                   label=f"{o.type} (margin {o.margin:g})" if o.type not in shown_types else None, zorder=2)
        )
        shown_types.add(o.type)
        ax.plot(*o.position, marker="+", color="#444444", ms=6, zorder=3)
        ax.annotate(o.type, o.position, xytext=(0, o.margin * 0 + 10), textcoords="offset points",
                    ha="center", va="bottom", fontsize=9, weight="bold", color="#222222", zorder=6)
    for i, (episode, label) in enumerate(zip(episodes, labels)):
        color = TRIAL_COLORS[i % len(TRIAL_COLORS)]
        p = episode.states[:, :2]
        ax.plot(p[:, 0], p[:, 1], "-", color=color, lw=1.6, alpha=0.9, zorder=4, label=label)
        ax.plot(p[:, 0], p[:, 1], "o", color=color, ms=3, zorder=5)
        if not episode.reached_goal:
            ax.plot(*p[-1], marker="x", color=color, ms=9, mew=2, zorder=6)
    ax.plot(*env.start[:2], marker="s", color="black", ms=8, ls="none", label="start", zorder=7)
    ax.plot(*env.goal, marker="*", color="gold", mec="black", ms=15, ls="none", label="goal", zorder=7)
    tol = env.controller.goal_tolerance
    ax.add_patch(Circle(env.goal, tol, fill=False, ls=":", color="#777777", zorder=1))
    ax.set_aspect("equal")
    _pad_limits(ax, env, episodes)
    ax.grid(True, alpha=0.3)
    ax.set_xlabel("x₁ [m]")
    ax.set_ylabel("x₂ [m]")
    ax.set_title(title or f"Environment {env.name}")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8, frameon=False)
    try:
        return _save(fig, path)
    finally:
        plt.close(fig)


def _pad_limits(ax, env: Environment, episodes: Sequence[Episode]) -> None:
    pts = [np.array(env.start[:2]), np.array(env.goal)]
    for o in env.obstacles:
        pts += [np.array(o.position) - o.margin, np.array(o.position) + o.margin]
    for e in episodes:
        pts += list(e.states[:, :2])
    pts = np.array(pts)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    pad = 0.08 * max(hi - lo) + 0.3
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)


def plot_clearance(
    env: Environment,
    episodes: Sequence[Episode],
    path: Path,
    labels: Sequence[str] | None = None,
) -> Path:
    """One subplot per obstacle: distance to its margin over time, for every trial."""
    plt = _pyplot()
    labels = list(labels) if labels else [f"Trial {i + 1}" for i in range(len(episodes))]
    n = len(env.obstacles)
    fig, axes = plt.subplots(n, 1, figsize=(7.0, 1.9 * n + 0.8), sharex=True, squeeze=False)
    dt = env.controller.dt
    for j, (ax, o) in enumerate(zip(axes[:, 0], env.obstacles)):
        for i, (episode, label) in enumerate(zip(episodes, labels)):
            t = np.arange(len(episode.clearance)) * dt
            ax.plot(t, episode.clearance[:, j], "-", color=TRIAL_COLORS[i % len(TRIAL_COLORS)], lw=1.6,
                    label=label.split("\n")[0])
        ax.axhline(0.0, color="#aa0000", lw=1.0, ls="--")
        ax.set_ylabel("clearance [m]")
        ax.set_title(f"{o.type} at ({o.position[0]:g}, {o.position[1]:g})", fontsize=9, loc="left")
        ax.grid(True, alpha=0.3)
    axes[-1, 0].set_xlabel("time [s]")
    axes[0, 0].legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8, frameon=False)
    fig.suptitle(f"Environment {env.name}: clearance to each obstacle (distance minus margin)", fontsize=10)
    try:
        return _save(fig, path)
    finally:
        plt.close(fig)
