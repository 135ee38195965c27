"""A study's plots.

``curve.png``    fraction of users satisfied against prompts typed, one curve per updater
``prompts.png``  how many prompts each user needed (or that it gave up)
``paths.png``    theta paths of a few users over the staircase of clearance against gamma
"""

from __future__ import annotations

import collections
import math
from pathlib import Path
from typing import Mapping, Sequence

from .files import write_atomic

COLOURS = {"paper": "#d62728", "adaptive": "#1f77b4", "additive": "#2ca02c"}


def where(settings) -> str:
    parts = list(settings.environments)
    if settings.random:
        parts.append(f"{settings.random} random")
    return ", ".join(parts)


def reader(settings) -> str:
    return "the oracle (true markers)" if settings.oracle else "the real interpreter"


def _colour(name: str, k: int) -> str:
    return COLOURS.get(name, f"C{k + 3}")


def median_of(values: Sequence[float]) -> float:
    v = sorted(values)
    m = len(v) // 2
    return float(v[m]) if len(v) % 2 else (v[m - 1] + v[m]) / 2


def _figure(width=7.5, height=4.5):
    from .render import _pyplot

    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(width, height), dpi=120)
    return plt, fig, ax


def _save(plt, fig, path: Path) -> Path:
    import io

    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", bbox_inches="tight")
    plt.close(fig)
    return write_atomic(Path(path), buffer.getvalue(), durable=False)


def plot_curve(users, settings, path: Path) -> Path | None:
    from .study import satisfied_curve

    if not users:
        return None
    plt, fig, ax = _figure()
    ks = list(range(settings.budget + 1))
    for k, n in enumerate(settings.updaters):
        curve = [100 * f for f in satisfied_curve(users, n, settings.budget)]
        done = [u["results"][n]["prompts"] for u in users if u["results"][n]["satisfied"]]
        median = f", median {median_of(done):g}" if done else ""
        ax.plot(ks, curve, marker="o", color=_colour(n, k), lw=2, label=f"{n}: {curve[-1]:.1f} %{median}")
    ax.set_xlabel("prompts typed")
    ax.set_ylabel("users satisfied [%]")
    ax.set_xticks(ks)
    ax.set_ylim(0, 100)
    ax.grid(alpha=0.3)
    ax.axhline(95, color="0.5", ls=":", lw=1)
    ax.text(0.05, 96, "95 %", color="0.4", fontsize=8, va="bottom")
    ax.set_title(f"{len(users)} simulated users, {where(settings)}; read by {reader(settings)}", fontsize=10)
    ax.legend(loc="lower right")
    return _save(plt, fig, path)


def plot_prompts(users, settings, path: Path) -> Path | None:
    if not users:
        return None
    plt, fig, ax = _figure(7.5, 3.8)
    n_up = len(settings.updaters)
    width = 0.8 / n_up
    ks = list(range(settings.budget + 2))
    for k, n in enumerate(settings.updaters):
        counts = collections.Counter(u["results"][n]["prompts"] if u["results"][n]["satisfied"] else
                                     settings.budget + 1 for u in users)
        heights = [100 * counts[i] / len(users) for i in ks]
        ax.bar([i + (k - (n_up - 1) / 2) * width for i in ks], heights, width, color=_colour(n, k), label=n)
    ax.set_xticks(ks, [str(i) for i in ks[:-1]] + ["not\nsatisfied"])
    ax.set_xlabel("prompts to satisfaction")
    ax.set_ylabel("users [%]")
    ax.grid(alpha=0.3, axis="y")
    ax.legend()
    return _save(plt, fig, path)


def pick_paths(users, settings, count: int = 4) -> list[dict]:
    """Users worth drawing: ones the updaters treated differently, in the named environments first."""
    if len(settings.updaters) < 2:
        chosen = [u for u in users if u["results"][settings.updaters[0]]["prompts"] >= 2]
        return chosen[:count]
    a, b = settings.updaters[0], settings.updaters[-1]

    def score(u):
        ra, rb = u["results"][a], u["results"][b]
        differ = ra["satisfied"] != rb["satisfied"]
        named = u["environment"] in settings.environments
        banded = sum(band is not None for band in u["bands"].values())
        one_type = banded == 1 and len(_asked_types(ra) | _asked_types(rb)) == 1
        return (not differ, not one_type, not named, -min(ra["prompts"], rb["prompts"]), u["index"])

    chosen = sorted((u for u in users if max(u["results"][n]["prompts"] for n in (a, b)) >= 2), key=score)
    return chosen[:count]


def _asked_types(result) -> set:
    return {t for tr in result["trials"][1:] if tr["meant"] for t, s in tr["meant"].items() if s}


def plot_paths(users, settings, environments, path: Path) -> Path | None:
    chosen = pick_paths(users, settings)
    if not chosen:
        return None
    import numpy as np

    from .parts import Parts
    from .study import Episodes

    by_name = {e.name: e for e in environments}
    episodes = Episodes(Parts())
    cols = min(2, len(chosen))
    rows = math.ceil(len(chosen) / cols)
    plt, fig, _ = _figure(6.2 * cols, 4.2 * rows)
    fig.clf()
    grid = np.exp(np.linspace(math.log(0.01), 0.0, 33))
    for k, u in enumerate(chosen):
        _path_panel(fig.add_subplot(rows, cols, k + 1), u, settings, by_name[u["environment"]], episodes, grid)
    fig.tight_layout()
    return _save(plt, fig, path)


def _path_panel(ax, u: dict, settings, env, episodes, grid) -> None:
    """One user: the staircase of the type it talked about most, its band, each updater's trials."""
    counts = collections.Counter(t for n in settings.updaters for tr in u["results"][n]["trials"][1:]
                                 if tr["meant"] for t, s in tr["meant"].items() if s)
    t = counts.most_common(1)[0][0] if counts else env.types[0]
    held = dict(u["results"][settings.updaters[-1]]["trials"][-1]["gamma"])
    stair = [episodes.run(env, {**held, t: float(g)}).min_clearance_by_type()[t] for g in grid]
    ax.plot(grid, stair, color="0.6", marker=".", ms=3, lw=1.2, label="clearance at γ, others held")
    band = u["bands"].get(t)
    if band:
        ax.axhspan(band[0], band[1], color="#2ca02c", alpha=0.15, label="the user's band")
    for j, n in enumerate(settings.updaters):
        _path_line(ax, u["results"][n], t, n, j)
    ax.set_xscale("log")
    ax.set_xlabel(f"γ of {t}")
    ax.set_ylabel(f"min clearance {t} [m]")
    others = sum(b is not None for other, b in u["bands"].items() if other != t)
    also = f"; {others} other type{'s' if others > 1 else ''} banded" if others else ""
    ax.set_title(f"user {u['index']} in {env.name}: trials in order{also}", fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="best")


def _path_line(ax, result: dict, t: str, name: str, j: int) -> None:
    """One updater's trials as (gamma, clearance) of type t, numbered (several numbers on a revisited point)."""
    trials = result["trials"]
    xs = [tr["gamma"][t] for tr in trials]
    ys = [tr["clearance"][t] for tr in trials]
    first, colour = j == 0, _colour(name, j)
    ax.plot(xs, ys, "-o", color=colour, ms=9 if first else 4.5, lw=1.4 if first else 1.1,
            mfc="white" if first else colour, alpha=0.9, zorder=3 + j,
            label=f"{name}: {'satisfied' if result['satisfied'] else 'not satisfied'} after {len(trials) - 1} prompts")
    seen: dict = {}
    for i, (x, y) in enumerate(zip(xs, ys)):
        seen.setdefault((round(math.log(x), 2), round(y, 2)), []).append(str(i + 1))
    for (lx, y), names in seen.items():
        ax.annotate(",".join(names), (math.exp(lx), y), textcoords="offset points", fontsize=7,
                    xytext=(-8, -12) if first else (6, 5), ha="right" if first else "left", color=colour)
