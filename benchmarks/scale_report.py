"""The tables and the plot of benchmarks/scale.py, and its targets."""

from __future__ import annotations

import sys
from pathlib import Path


def meets_targets(cell: dict) -> bool:
    """ours <= 0.2 of IPOPT in median and p90 (first episode too), no step over 2x IPOPT's median."""
    return (max(cell["ratio_median"], cell["ratio_p90"], cell["first_ratio_median"], cell["first_ratio_p90"]) <= 0.2
            and cell["worst_over_ipopt_median"] <= 2.0 and not cell["differences"])


def print_table(report: dict, label: str = "ours") -> None:
    from rich.console import Console
    from rich.table import Table

    console = Console() if sys.stdout.isatty() else Console(width=200)
    table = Table(title=f"ms per step on random clutter: {label} (second episode), first episode, IPOPT")
    for column in ("J", "N", "steps", "ours med/p90/max", "IPOPT med/p90/max", "ratio med", "ratio p90",
                   "first med/p90/max", "first ratio med/p90", "worst / IPOPT med", "SCP it mean/max",
                   "cap", "build ms", "targets"):
        table.add_column(column, justify="right")
    for c in report["cells"]:
        o, f, i = c["ours"], c["first"], c["ipopt"]
        table.add_row(
            str(c["J"]), str(c["N"]), str(i["steps"]),
            f"{o['median']:.2f}/{o['p90']:.2f}/{o['max']:.1f}",
            f"{i['median']:.2f}/{i['p90']:.2f}/{i['max']:.1f}",
            f"{c['ratio_median']:.3f}", f"{c['ratio_p90']:.3f}",
            f"{f['median']:.2f}/{f['p90']:.2f}/{f['max']:.1f}",
            f"{c['first_ratio_median']:.3f}/{c['first_ratio_p90']:.3f}",
            f"{c['worst_over_ipopt_median']:.2f}", f"{c.get('scp_iterations_mean', 0):.2f}/{c['scp_iterations_max']}",
            "-" if c["unconverged_steps"] is None else str(c["unconverged_steps"]),
            f"{c['build_ms_max']:.0f}",
            "[green]met[/]" if meets_targets(c) else "[red]missed[/]",
        )
    console.print(table)
    console.print(f"{report['seeds']} seeds per cell, {report.get('clock', 'wall')} clock. cap: our steps stopped on the SCP iteration cap, both "
                  "episodes. build ms: our construction, the largest over seeds (IPOPT's build and ours are "
                  "outside the step times). targets: ours <= 0.2 of IPOPT in median and p90, first episode "
                  "too, no step over 2x IPOPT's median, the same closed loop.")
    for c in report["cells"]:
        for d in c["differences"]:
            console.print(f"[yellow]differs[/]: {d}")
        for name in c["stuck"]:
            console.print(f"neither reached the goal (same closed loop, stuck in the clutter): {name}")


def markdown_table(report: dict) -> str:
    """The table in Markdown, for the notes."""
    lines = ["| J | N | steps | ours med / p90 / max | IPOPT med / p90 / max | ratio med | ratio p90 "
             "| first episode med / p90 / max | first ratio med / p90 | worst / IPOPT med | cap |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in report["cells"]:
        o, f, i = c["ours"], c["first"], c["ipopt"]
        lines.append(
            f"| {c['J']} | {c['N']} | {i['steps']} | {o['median']:.2f} / {o['p90']:.2f} / {o['max']:.1f} "
            f"| {i['median']:.2f} / {i['p90']:.2f} / {i['max']:.1f} | {c['ratio_median']:.3f} | {c['ratio_p90']:.3f} "
            f"| {f['median']:.2f} / {f['p90']:.2f} / {f['max']:.1f} "
            f"| {c['first_ratio_median']:.3f} / {c['first_ratio_p90']:.3f} | {c['worst_over_ipopt_median']:.2f} "
            f"| {'-' if c.get('unconverged_steps') is None else c['unconverged_steps']} |")
    return "\n".join(lines)


def plot(report: dict, path: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import NullFormatter, NullLocator

    Ns = sorted({c["N"] for c in report["cells"]})
    fig, axes = plt.subplots(1, len(Ns), figsize=(4.6 * len(Ns), 4.6), squeeze=False, sharey=True)
    for ax, N in zip(axes[0], Ns):
        cells = [c for c in report["cells"] if c["N"] == N]
        J = [c["J"] for c in cells]
        for key, label, colour in (("ours", "ours", "tab:blue"), ("first", "ours, first episode", "tab:green"),
                                   ("ipopt", "IPOPT", "tab:red")):
            ax.plot(J, [c[key]["median"] for c in cells], "o-", color=colour, label=f"{label}, median")
            ax.plot(J, [c[key]["p90"] for c in cells], "s--", color=colour, alpha=0.7, label=f"{label}, p90")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.xaxis.set_minor_locator(NullLocator())
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_xticks(J, [str(j) for j in J])
        ax.set_title(f"horizon N = {N}")
        ax.set_xlabel("obstacles J")
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].set_ylabel("ms per step")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=9, frameon=False)
    fig.suptitle("MPC-CBF step time on random clutter: ours (SCP on Clarabel) and the exact NMPC (IPOPT)")
    fig.tight_layout(rect=(0, 0.12, 1, 1))
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def variant_reports(report: dict) -> dict:
    """label -> a report of the same form for each compared variant."""
    labels = report["cells"][0].get("variants", {}) if report["cells"] else {}
    return {label: {**report, "cells": [c["variants"][label] for c in report["cells"]]} for label in labels}
