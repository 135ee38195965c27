"""What the commands share: consoles, one-line errors, options, the progress bar, the summary."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import List, NoReturn, Sequence

import typer
from rich.console import Console

from ..terminal import counted, metres, shown

console = Console(highlight=False)
err_console = Console(stderr=True, highlight=False)

DEFAULT_OUT = Path("chatmpc-out")
ENV_HELP = "Environment: A or B (shipped with ChatMPC, any case) or the path of a YAML file."
ENV_METAVAR = "NAME|FILE"
MODEL_HELP = "Sentence model: a SentenceTransformer folder, or a name already in the local cache " \
             "(default: all-MiniLM-L6-v2, shipped). Nothing is ever downloaded."
UPDATE_HELP = ("Parameter updater f_up: paper (θ ← d^s θ), additive (θ + d s) or adaptive (the paper's step "
               "until a type is bracketed, then bisection in log γ). Default: adaptive.")
UPDATE_CONSTANT_HELP = ("The update constant d for every type, instead of the environment's update_constant "
                        "(above 1 for paper and adaptive; a step in γ for additive, default 0.1; at most 100).")


class UsageError(Exception):
    """Bad input from the user; reported as one line, exit status 2."""


MAX_ERROR = 2000


def fail(message: str, code: int = 2) -> NoReturn:
    """Print one line, ``error: message`` (made inert: it often holds a path or a
    type name from the user), and exit with ``code``."""
    err_console.print(f"[bold red]error:[/] {shown(message, MAX_ERROR)}", soft_wrap=True)
    raise typer.Exit(code)


# ------------------------------------------------------- options checked before work

def check_out_folder(option: str, path: Path) -> Path:
    """Exit with a one-line error unless files can be written in folder ``path``;
    clear the temporary files a killed run left there."""
    from ..files import clean_stale_temps
    from ..paths import folder_problem

    problem = folder_problem(path)
    if problem:
        fail(f"{option} {path}: {problem}")
    clean_stale_temps(Path(path))
    return Path(path)


def check_out_file(option: str, path: Path | None, streams: bool = True) -> Path | None:
    """Exit with a one-line error unless ``path`` can be written (``-``, standard
    output, is fine; so, with ``streams``, are /dev/null and FIFOs)."""
    from ..files import clean_stale_temps
    from ..paths import STDOUT, file_problem

    if path is None or (streams and str(path) == STDOUT):
        return path
    problem = file_problem(path, streams=streams)
    if problem:
        fail(f"{option} {path}: {problem}")
    clean_stale_temps(Path(path).resolve().parent)
    return Path(path)


def write_failed(what: str, path: Path, exc: OSError) -> str:
    """The words for an output that could not be written after the work was done."""
    from ..files import reason

    return f"{what} {path} not written ({reason(exc)})"


def to_stdout(path: Path | None) -> bool:
    """Is ``--json -`` asking for the record on standard output?"""
    return path is not None and str(path) == "-"


def report_console(json_path: Path | None) -> Console:
    """Where the summary goes: standard error when the record has standard output."""
    return err_console if to_stdout(json_path) else console


def parse_gamma_options(values: List[str] | None, types: Sequence[str]) -> dict[str, float]:
    """``--gamma vase=0.2`` options into a mapping of the environment's types: a type's case
    and spacing do not matter (``VASE=0.2``), and one type given twice is refused."""
    from ..theta import match_type, parse_number, split_assignment

    out: dict[str, float] = {}
    for item in values or []:
        try:
            name, number = split_assignment(item)
            value = parse_number(number)
        except ValueError as exc:
            raise UsageError(f"--gamma {exc}") from None
        t = match_type(name, types)
        if t is None:
            raise UsageError(f"--gamma: no obstacle of type '{name}' here; types are {', '.join(types)}")
        if t in out:
            raise UsageError(f"--gamma {t} given twice ({out[t]:g} and {value:g}); give each type once")
        out[t] = value
    return out


def check_updater(name: str | None, constant: float | None, option: str = "--update"):
    """The updater named by an option, its constant checked; one-line error, exit 2, otherwise."""
    from ..interpreter.updater import DEFAULT_UPDATER, UPDATER_NAMES, get_updater
    from ..theta import update_constant_problem

    try:
        updater = get_updater(DEFAULT_UPDATER if name is None else name)     # '' names no updater
    except ValueError:
        fail(f"{option} {name!r}: expected {', '.join(UPDATER_NAMES)}")
    problem = None if constant is None else update_constant_problem(float(constant), updater.mode)
    if problem:
        fail(f"--update-constant {constant:g}: the update constant d {problem} (updater {updater.name})")
    return updater


def relative(path) -> str:
    """A path as the user reads it best: relative to the working folder when it is inside it."""
    import os

    from ..terminal import shown

    path = Path(path)
    try:
        rel = os.path.relpath(path)
    except ValueError:
        rel = str(path)
    return shown(rel if not rel.startswith("..") else str(path), None)


def load_env(name: str):
    from ..environment import ConfigError
    from ..environment_file import load_environment

    try:
        return load_environment(name)
    except ConfigError as exc:
        fail(str(exc))


def write_json(path: Path, payload: dict) -> None:
    """The record as standard JSON: to standard output for ``-``, written through a
    character device or FIFO, or atomically to a file."""
    from ..files import json_text, write_atomic

    text = json_text(payload) + "\n"
    if to_stdout(path):
        sys.stdout.write(text)
        sys.stdout.flush()
    else:
        write_atomic(Path(path), text, streams=True)


PROGRESS_AFTER = 0.3     # seconds: a progress bar for episodes that take longer than this


def run_with_progress(env, gamma, controller=None, label: str = "Trial"):
    """Run one episode; a progress bar appears once it has taken longer than PROGRESS_AFTER."""
    import time

    from ..episode import run_episode

    started = time.perf_counter()
    shown: list = []

    def progress(k: int, total: int) -> None:
        if not shown and time.perf_counter() - started > PROGRESS_AFTER:
            from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

            bar = Progress(TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(),
                           TextColumn("steps"), TimeElapsedColumn(), console=err_console, transient=True)
            bar.start()
            shown.append((bar, bar.add_task(f"{shown_name(label)} in {shown_name(env.name)}", total=total)))
        if shown:
            bar, task = shown[0]
            bar.update(task, completed=k)

    try:
        return run_episode(env, gamma, controller=controller, progress=progress)
    finally:
        if shown:
            shown[0][0].stop()


def shown_name(text) -> str:
    from ..terminal import shown

    return shown(text, 60)


def summary_table(env, episode, title: str = "Episode"):
    """The summary of one episode: goal, gammas, clearance per obstacle, violations, solve times."""
    import numpy as np
    from rich.table import Table

    from ..terminal import shown

    table = Table(title=title, title_justify="left", show_header=False, box=None, pad_edge=False)
    table.add_column(style="bold")
    table.add_column()
    reached = "[green]yes[/]" if episode.reached_goal else "[bold red]no[/] (stopped at max_steps)"
    table.add_row("environment", f"{shown(env.name, 60)}  ({shown(env.source)})")
    table.add_row("goal reached", f"{reached} after {episode.steps} steps ({episode.steps * env.controller.dt:.1f} s)")
    table.add_row("γ", "  ".join(f"{shown(t, 40)}={g:.4g}" for t, g in list(episode.gamma.items())[:12]))
    obstacles = list(zip(env.obstacles, episode.min_clearance))
    for o, c in obstacles[:12]:
        table.add_row(f"min clearance {shown(o.type, 40)}", f"{metres(c)} m   (at {o.position[0]:g}, {o.position[1]:g})")
    if len(obstacles) > 12:
        nearest = min(obstacles, key=lambda oc: oc[1])
        table.add_row("", f"... and {len(obstacles) - 12} more obstacles; nearest overall "
                          f"{shown(nearest[0].type, 40)} {metres(nearest[1])} m")
    v, inside = episode.softened_steps, episode.steps_inside_margin
    table.add_row("softened steps", "[green]0[/]" if v == 0 else f"[red]{v}[/] (no safe input there)")
    if inside:
        table.add_row("inside a margin", f"[bold red]{counted(inside, 'state')}[/] with h < 0")
    if episode.unconverged_steps:
        table.add_row("not converged", f"[yellow]{episode.unconverged_steps} steps stopped before the SCP "
                                       "converged (iteration cap or solver failure)[/]")
    if episode.steps:
        table.add_row(
            "solve time per step",
            f"median {1e3 * float(np.median(episode.step_seconds)):.2f} ms, "
            f"max {1e3 * float(np.max(episode.step_seconds)):.2f} ms; "
            f"SCP iterations median {int(np.median(episode.iterations))}"
            + (f" ({int(np.sum(episode.iterations == 0))} steps: Newton's method from the warm start)"
               if np.any(episode.iterations == 0) else ""),
        )
    return table


def trial_runner(env, gamma, controller, label):
    return run_with_progress(env, gamma, controller, label=label)
