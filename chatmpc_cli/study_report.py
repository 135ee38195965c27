"""A study's record and Markdown report (the plots are ``study_plots.py``).

``curve.png``    fraction of users satisfied against prompts typed, one curve per updater
``prompts.png``  how many prompts each user needed (or that it gave up)
``paths.png``    theta paths of a few users over the staircase of clearance against gamma
"""

from __future__ import annotations

import collections
import os
from pathlib import Path
from typing import Mapping, Sequence

from .files import write_atomic
from .study_plots import median_of, plot_curve, plot_paths, plot_prompts, reader, where

def study_record(settings, summary: Sequence[dict], users: Sequence[dict]) -> dict:
    """The ``--json`` record: the same seed gives the same record, however it was run."""
    return {"settings": settings.to_dict(), "summary": list(summary), "users": list(users)}


# ----------------------------------------------------------------------------- terminal

def print_summary(console, summary: Sequence[dict], settings) -> None:
    from rich.table import Table

    table = Table(title=f"Study: {summary[0]['users'] if summary else 0} users in {where(settings)}, "
                        f"read by {reader(settings)}", title_justify="left")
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
        f"{settings.users} simulated users in {len(environments)} environments ({where(settings)}), user i in "
        f"environment i mod {len(environments)}; updaters {', '.join(settings.updaters)}; at most "
        f"{settings.budget} prompts each; seed {settings.seed}; sentences read by {reader(settings)}.",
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
            median = f"{median_of(done):g}" if done else "—"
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
