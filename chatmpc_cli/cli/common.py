"""What the commands share: consoles, one-line errors, options, the progress bar, the summary."""

from __future__ import annotations

import json
from pathlib import Path
from typing import List, NoReturn

import typer
from rich.console import Console

console = Console(highlight=False)
err_console = Console(stderr=True, highlight=False)

DEFAULT_OUT = Path("chatmpc-out")
ENV_HELP = "Environment: A or B (shipped with ChatMPC) or the path of a YAML file."
MODEL_HELP = "SentenceTransformer model folder or locally cached name (default: all-MiniLM-L6-v2)."
UPDATE_HELP = ("Parameter updater f_up: paper (θ ← d^s θ), additive (θ + d s) or adaptive (the paper's step, "
               "halved for a type each time its marker reverses). Default: adaptive.")
UPDATE_CONSTANT_HELP = ("The update constant d for every type, instead of the environment's update_constant "
                        "(above 1 for paper and adaptive; a step in γ for additive, default 0.1).")


class UsageError(Exception):
    """Bad input from the user; reported as one line, exit status 2."""


def fail(message: str, code: int = 2) -> NoReturn:
    err_console.print(f"[bold red]error:[/] {message}", soft_wrap=True)
    raise typer.Exit(code)


def parse_gamma_options(values: List[str] | None) -> dict[str, float]:
    """``--gamma vase=0.2`` options into a mapping (types may contain spaces)."""
    from ..theta import parse_number, split_assignment

    out: dict[str, float] = {}
    for item in values or []:
        try:
            name, number = split_assignment(item)
            out[name] = parse_number(number)
        except ValueError as exc:
            raise UsageError(f"--gamma {exc}") from None
    return out


def check_updater(name: str | None, constant: float | None, option: str = "--update"):
    """The updater named by an option, its constant checked; one-line error, exit 2, otherwise."""
    from ..interpreter.updater import DEFAULT_UPDATER, UPDATER_NAMES, check_constant, get_updater

    try:
        updater = get_updater(name or DEFAULT_UPDATER)
    except ValueError:
        fail(f"{option} {name!r}: expected {', '.join(UPDATER_NAMES)}")
    if constant is not None:
        try:
            check_constant("every type", float(constant), updater.mode)
        except ValueError as exc:
            fail(f"--update-constant {constant:g}: {exc} (updater {updater.name})")
    return updater


def load_env(name: str):
    from ..environment import ConfigError, load_environment

    try:
        return load_environment(name)
    except ConfigError as exc:
        fail(str(exc))


def write_json(path: Path, payload: dict) -> None:
    from ..files import write_atomic

    write_atomic(Path(path), json.dumps(payload, indent=1) + "\n")


def run_with_progress(env, gamma, controller=None, label: str = "Trial"):
    """Run one episode, showing a progress bar while it drives."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from ..episode import run_episode

    with Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("steps"),
        TimeElapsedColumn(),
        console=err_console,
        transient=True,
    ) as progress:
        task = progress.add_task(f"{label} in {env.name}", total=env.controller.max_steps)
        return run_episode(
            env, gamma, controller=controller, progress=lambda k, total: progress.update(task, completed=k)
        )


def summary_table(env, episode, title: str = "Episode"):
    import numpy as np
    from rich.table import Table

    table = Table(title=title, title_justify="left", show_header=False, box=None, pad_edge=False)
    table.add_column(style="bold")
    table.add_column()
    reached = "[green]yes[/]" if episode.reached_goal else "[red]no[/] (stopped at max_steps)"
    table.add_row("environment", f"{env.name}  ({env.source})")
    table.add_row("goal reached", f"{reached} after {episode.steps} steps ({episode.steps * env.controller.dt:.1f} s)")
    table.add_row("gamma", "  ".join(f"{t}={g:.4g}" for t, g in episode.gamma.items()))
    for o, c in zip(env.obstacles, episode.min_clearance):
        table.add_row(
            f"min clearance {o.type}",
            f"{c:.3f} m   (at {o.position[0]:g}, {o.position[1]:g})",
        )
    v = episode.barrier_violations
    table.add_row("barrier violations", "[green]0[/]" if v == 0 else f"[red]{v}[/] steps softened")
    if episode.steps:
        table.add_row(
            "solve time per step",
            f"median {1e3 * float(np.median(episode.step_seconds)):.2f} ms, "
            f"max {1e3 * float(np.max(episode.step_seconds)):.2f} ms; "
            f"SCP iterations median {int(np.median(episode.iterations))}",
        )
    return table




def trial_runner(env, gamma, controller, label):
    return run_with_progress(env, gamma, controller, label=label)
