"""A study's record, Markdown report and plots.

``curve.png``    fraction of users satisfied against prompts typed, one curve per updater
``prompts.png``  how many prompts each user needed (or that it gave up)
``paths.png``    theta paths of a few users over the staircase of clearance against gamma
"""

from __future__ import annotations

import collections
import math
import os
from pathlib import Path
from typing import Mapping, Sequence

from .files import write_atomic

COLOURS = {"paper": "#d62728", "adaptive": "#1f77b4", "additive": "#2ca02c"}


def study_record(settings, summary: Sequence[dict], users: Sequence[dict]) -> dict:
    """The ``--json`` record: the same seed gives the same record, however it was run."""
    return {"settings": settings.to_dict(), "summary": list(summary), "users": list(users)}


def _colour(name: str, k: int) -> str:
    return COLOURS.get(name, f"C{k + 3}")


def _where(settings) -> str:
    parts = list(settings.environments)
    if settings.random:
        parts.append(f"{settings.random} random")
    return ", ".join(parts)


def _reader(settings) -> str:
    return "the oracle (true markers)" if settings.oracle else "the real interpreter"


# ----------------------------------------------------------------------------- terminal

def print_summary(console, summary: Sequence[dict], settings) -> None:
    from rich.table import Table

    table = Table(title=f"Study: {summary[0]['users'] if summary else 0} users in {_where(settings)}, "
                        f"read by {_reader(settings)}", title_justify="left")
    for head in ("updater", "environment", "users", "satisfied", "median prompts", "violations",
                 "softened", "interpreter errors"):
        table.add_column(head, justify="left" if head in ("updater", "environment") else "right")
    for row in summary:
        if row["environment"] not in ("all", *settings.environments):
            continue
        median = "—" if row["median_prompts"] is None else f"{row['median_prompts']:g}"
        table.add_row(row["update"], row["environment"], str(row["users"]),
                      f"{row['satisfied']} ({100 * row['satisfied_fraction']:.1f} %)", median,
                      str(row["barrier_violations"]), str(row.get("softened_steps", 0)),
                      str(row["interpreter_errors"]))
    # into a file or a pipe the table is printed whole, not cut to 80 columns
    if not console.is_terminal and console.width < 140:
        from rich.console import Console

        console = Console(file=console.file, width=140, highlight=False)
    console.print(table)


# ----------------------------------------------------------------------------- report

def write_report(settings, environments, summary: Sequence[dict], users: Sequence[dict], out: Path) -> dict:
    """report.md and the three pictures in ``out``; returns their paths by kind."""
    out = Path(out)
    pictures = {
        "curve": plot_curve(users, settings, out / "curve.png"),
        "prompts": plot_prompts(users, settings, out / "prompts.png"),
        "paths": plot_paths(users, settings, environments, out / "paths.png"),
    }
    pictures = {k: v for k, v in pictures.items() if v is not None}
    text = markdown(settings, environments, summary, users, pictures, out)
    pictures["report"] = write_atomic(out / "report.md", text)
    return pictures


def markdown(settings, environments, summary, users, pictures, out: Path) -> str:
    b = settings.behaviour
    lines = [
        "# ChatMPC study", "",
        f"{settings.users} simulated users in {len(environments)} environments ({_where(settings)}), user i in "
        f"environment i mod {len(environments)}; updaters {', '.join(settings.updaters)}; at most "
        f"{settings.budget} prompts each; seed {settings.seed}; sentences read by {_reader(settings)}.",
        f"Bands: half-width {b.half_width[0]:g}–{b.half_width[1]:g} m, indifferent to a type with probability "
        f"{b.indifferent_rate:g}; sentences: {b.pair_rate:g} about two types (when two are out), typos "
        f"{b.typo_rate:g}, off-topic {b.off_topic_rate:g}, asking the opposite {b.wrong_rate:g}.", "",
        "## Summary", "",
        "| updater | users | satisfied | median prompts (satisfied users) | satisfied at Trial 1 | barrier "
        "violations (inside a margin) | softened steps | interpreter errors | reversed readings |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    starts = {n: sum(u["results"][n]["satisfied"] and u["results"][n]["prompts"] == 0 for u in users)
              for n in settings.updaters}
    for row in (r for r in summary if r["environment"] == "all"):
        median = "—" if row["median_prompts"] is None else f"{row['median_prompts']:g}"
        lines.append(f"| {row['update']} | {row['users']} | {row['satisfied']} "
                     f"({100 * row['satisfied_fraction']:.1f} %) | {median} | {starts[row['update']]} | "
                     f"{row['barrier_violations']} | {row.get('softened_steps', 0)} | "
                     f"{row['interpreter_errors']} of {row['prompts']} | "
                     f"{row['reversals']} |")
    lines += ["", *_picture(pictures, "curve", out), "", "## By environment", "",
              "| environment | " + " | ".join(f"{n}: satisfied, median" for n in settings.updaters) + " |",
              "|---|" + "---|" * len(settings.updaters)]
    for name, group in _groups(settings, environments):
        cells = []
        for n in settings.updaters:
            mine = [u["results"][n] for u in users if u["environment"] in group]
            done = sorted(r["prompts"] for r in mine if r["satisfied"])
            median = f"{_median(done):g}" if done else "—"
            cells.append(f"{len(done)}/{len(mine)}, {median}" if mine else "—")
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    lines += ["", "## Users left unsatisfied, by what their last prompt did", "", *_unsatisfied(settings, users),
              "", "## Prompts to satisfaction", "", *_picture(pictures, "prompts", out), "",
              "## θ paths over the staircase", "",
              "Each panel: the minimum clearance of one type against its γ (the other types held where the "
              "adaptive updater left them), the user's band shaded, and the trials of each updater in order.", "",
              *_picture(pictures, "paths", out), ""]
    return "\n".join(lines)


def _picture(pictures: Mapping[str, Path], kind: str, out: Path) -> list[str]:
    if kind not in pictures:
        return []
    return [f"![{kind}]({Path(os.path.relpath(pictures[kind], out)).as_posix()})"]


def _groups(settings, environments):
    named = list(settings.environments)
    for n in named:
        yield n, {n}
    randoms = {e.name for e in environments} - set(named)
    if randoms:
        yield f"{len(randoms)} random", randoms


def _median(values: Sequence[float]) -> float:
    v = sorted(values)
    m = len(v) // 2
    return float(v[m]) if len(v) % 2 else (v[m - 1] + v[m]) / 2


def _unsatisfied(settings, users) -> list[str]:
    lines = ["| updater | unsatisfied | last prompt: as asked | opposite | no change | at bound | misread / "
             "nothing asked | ending in a two-θ oscillation |", "|---|---|---|---|---|---|---|---|"]
    for n in settings.updaters:
        counts = collections.Counter()
        left = [u["results"][n] for u in users if not u["results"][n]["satisfied"]]
        for r in left:
            last = r["trials"][-1]
            labels = set(last["outcome"].values())
            for label in ("at bound", "opposite", "no change", "as asked"):
                if label in labels:
                    counts[label] += 1
                    break
            else:
                counts["other"] += 1
        lines.append(f"| {n} | {len(left)} | {counts['as asked']} | {counts['opposite']} | {counts['no change']} | "
                     f"{counts['at bound']} | {counts['other']} | {sum(oscillates(r) for r in left)} |")
    return lines


def oscillates(result: dict) -> bool:
    """Do the last four trials visit at most two θ (back and forth across the band)?"""
    thetas = [tuple(sorted(t["gamma"].items())) for t in result["trials"]]
    return len(thetas) >= 4 and len(set(thetas[-4:])) <= 2


# ----------------------------------------------------------------------------- pictures

def _figure(width=7.5, height=4.5):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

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
        median = f", median {_median(done):g}" if done else ""
        ax.plot(ks, curve, marker="o", color=_colour(n, k), lw=2, label=f"{n}: {curve[-1]:.1f} %{median}")
    ax.set_xlabel("prompts typed")
    ax.set_ylabel("users satisfied [%]")
    ax.set_xticks(ks)
    ax.set_ylim(0, 100)
    ax.grid(alpha=0.3)
    ax.axhline(95, color="0.5", ls=":", lw=1)
    ax.text(0.05, 96, "95 %", color="0.4", fontsize=8, va="bottom")
    ax.set_title(f"{len(users)} simulated users, {_where(settings)}; read by {_reader(settings)}", fontsize=10)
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
