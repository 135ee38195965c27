"""The command line: run (one episode), interpret, chat and replay.

Commands are thin: they parse options, call the library, and print with rich.
Heavy imports (cvxpy, matplotlib, torch) happen inside the commands that need them.
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path
from typing import List, NoReturn, Optional

import typer
from rich.console import Console

app = typer.Typer(
    name="chatmpc",
    help="ChatMPC: personalize an MPC-CBF robot controller through plain-language chat.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
console = Console(highlight=False)
err_console = Console(stderr=True, highlight=False)

DEFAULT_OUT = Path("chatmpc-out")
ENV_HELP = "Environment: A or B (shipped with ChatMPC) or the path of a YAML file."


@app.callback()
def _root(
    version: bool = typer.Option(False, "--version", help="Show the version and exit.", is_eager=True),
) -> None:
    """ChatMPC: personalize an MPC-CBF robot controller through plain-language chat."""
    if version:
        from . import __version__

        console.print(f"chatmpc {__version__}")
        raise typer.Exit()


class UsageError(Exception):
    """Bad input from the user; reported as one line, exit status 2."""


def fail(message: str, code: int = 2) -> NoReturn:
    err_console.print(f"[bold red]error:[/] {message}", soft_wrap=True)
    raise typer.Exit(code)


def parse_gamma_options(values: List[str] | None) -> dict[str, float]:
    """``--gamma vase=0.2`` options into a mapping (types may contain spaces)."""
    out: dict[str, float] = {}
    for item in values or []:
        name, sep, number = item.rpartition("=")
        name = " ".join(name.split())
        if not sep or not name:
            raise UsageError(f"--gamma {item!r}: expected TYPE=VALUE, for example vase=0.2")
        try:
            out[name] = float(number)
        except ValueError:
            raise UsageError(f"--gamma {item!r}: {number!r} is not a number") from None
    return out


def _load_env(name: str):
    from .environment import ConfigError, load_environment

    try:
        return load_environment(name)
    except ConfigError as exc:
        fail(str(exc))


def _write_json(path: Path, payload: dict) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(json.dumps(payload, indent=1) + "\n", encoding="utf-8")
    os.replace(tmp, path)


def run_with_progress(env, gamma, controller=None, label: str = "Trial"):
    """Run one episode, showing a progress bar while it drives."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from .episode import run_episode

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


@app.command()
def run(
    env: str = typer.Option("A", "--env", "-e", help=ENV_HELP),
    gamma: Optional[List[str]] = typer.Option(
        None, "--gamma", "-g", help="Barrier rate of one obstacle type, TYPE=VALUE in (0, 1]; repeatable."
    ),
    out: Path = typer.Option(DEFAULT_OUT, "--out", "-o", help="Folder for the picture."),
    json_path: Optional[Path] = typer.Option(None, "--json", help="Also write the episode record as JSON here."),
) -> None:
    """Run one episode from start to goal and draw it."""
    from .environment import ConfigError

    environment = _load_env(env)
    try:
        gammas = _gamma(environment, parse_gamma_options(gamma))
    except (UsageError, ConfigError) as exc:
        fail(str(exc))
    episode = run_with_progress(environment, gammas, label="Running")
    from .render import plot_map

    picture = plot_map(environment, [episode], Path(out) / f"run-{_slug(environment.name)}.png")
    console.print(summary_table(environment, episode))
    console.print(f"picture: {picture}")
    if json_path is not None:
        _write_json(json_path, episode.to_dict())
        console.print(f"record:  {json_path}")


@app.command()
def interpret(
    text: Optional[List[str]] = typer.Argument(
        None, help="Prompts, one per argument. Without any, one prompt per line is read from standard input."
    ),
    env: str = typer.Option("A", "--env", "-e", help=ENV_HELP),
    model: Optional[str] = typer.Option(
        None, "--model", "-m", help="SentenceTransformer model folder or locally cached name (default: all-MiniLM-L6-v2)."
    ),
    update: str = typer.Option("multiplicative", "--update", help="Parameter updater: multiplicative or additive."),
    gamma_min: float = typer.Option(0.01, "--gamma-min", help="Lower bound of every gamma, in (0, 1]."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON object per prompt instead of tables."),
) -> None:
    """Show how prompts change theta: the update marker and gamma before and after.

    Theta starts at the environment's gamma0 and is carried from one prompt to the next.
    """
    from rich.markup import escape
    from rich.table import Table

    from .interpreter import MODES, Interpreter, ModelError, PromptError

    environment = _load_env(env)
    if update not in MODES:
        fail(f"--update {update!r}: expected {' or '.join(MODES)}")
    if not (0 < gamma_min <= 1):
        fail(f"--gamma-min {gamma_min:g}: must lie in (0, 1]")
    interpreter = Interpreter(environment.types, model=model)
    try:
        interpreter.load()
    except ModelError as exc:
        fail(str(exc))

    def prompts():
        if text:
            for k, item in enumerate(text, 1):
                yield f"prompt {k}", item, None
            return
        for k, raw in enumerate(sys.stdin.buffer, 1):
            raw = raw.rstrip(b"\r\n")
            try:
                line = raw.decode("utf-8")
            except UnicodeDecodeError as exc:
                yield f"line {k}", None, f"not valid UTF-8 (byte {exc.start + 1})"
                continue
            if line.strip():
                yield f"line {k}", line, None

    theta = {t: float(environment.gamma0[t]) for t in environment.types}
    failed = 0
    for where, prompt, problem in prompts():
        if problem is None:
            try:
                result = interpreter.interpret(
                    prompt, theta, environment.update_constant, mode=update, gamma_min=gamma_min
                )
            except PromptError as exc:
                problem = str(exc)
        if problem is not None:
            failed += 1
            err_console.print(f"[bold red]error:[/] {where}: {problem}", soft_wrap=True, markup=True)
            continue
        theta = dict(result.gamma_after)
        if as_json:
            sys.stdout.write(json.dumps(result.as_dict(), ensure_ascii=False) + "\n")
            sys.stdout.flush()
            continue
        console.print(f"[bold]> {escape(result.prompt)}[/]", soft_wrap=True)
        table = Table(show_edge=False, box=None, padding=(0, 2))
        table.add_column("type")
        table.add_column("marker", justify="right")
        table.add_column("gamma before", justify="right")
        table.add_column("gamma after", justify="right")
        for t in environment.types:
            s = result.marker[t]
            shown = {-1: "[red]-1[/]", 0: "0", 1: "[green]+1[/]"}[s]
            table.add_row(t, shown, f"{result.gamma_before[t]:.4g}", f"{result.gamma_after[t]:.4g}")
        console.print(table, markup=True)
        console.print(f"  [dim]{escape(result.note)}[/]", soft_wrap=True)
    if failed:
        raise typer.Exit(1)


def _gamma(environment, values: dict[str, float]) -> dict[str, float]:
    from .episode import gamma_for

    return gamma_for(environment, values)


def _slug(name: str) -> str:
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in name) or "env"


def main() -> None:
    try:
        app()
    except KeyboardInterrupt:
        err_console.print("interrupted")
        sys.exit(130)


if __name__ == "__main__":
    main()
