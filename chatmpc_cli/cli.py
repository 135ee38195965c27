"""The command line: run (one episode), interpret, chat and replay.

Commands are thin: they parse options, call the library, and print with rich.
Heavy imports (cvxpy, matplotlib, torch) happen inside the commands that need them.
"""

from __future__ import annotations

import json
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
    from .files import write_atomic

    write_atomic(Path(path), json.dumps(payload, indent=1) + "\n")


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
    if episode.unconverged_steps:
        table.add_row("not converged", f"[yellow]{episode.unconverged_steps} steps stopped before the SCP converged (iteration cap or solver failure)[/]")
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
    from .episode import gamma_for

    environment = _load_env(env)
    try:
        gammas = gamma_for(environment, parse_gamma_options(gamma))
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


def _slug(name: str) -> str:
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in name) or "env"


def _trial_runner(env, gamma, controller, label):
    return run_with_progress(env, gamma, controller, label=label)


@app.command()
def chat(
    env: str = typer.Option("A", "--env", "-e", help=ENV_HELP),
    profile: Optional[Path] = typer.Option(
        None, "--profile", "-p", help="JSON profile with θ and its history (default: OUT/profile.json); resumed if it exists."
    ),
    out: Path = typer.Option(DEFAULT_OUT, "--out", "-o", help="Folder for the pictures (and the default profile)."),
    model: Optional[str] = typer.Option(
        None, "--model", "-m", help="SentenceTransformer model folder or locally cached name (default: all-MiniLM-L6-v2)."
    ),
) -> None:
    """Personalize the controller by chatting: each sentence updates θ and the robot drives again.

    Trial 1 runs with the current θ; then type sentences or /help for the commands.
    """
    from rich.markup import escape

    from .chat import Chat, line_reader
    from .interpreter import ModelError
    from .session import ProfileError, open_session

    environment = _load_env(env)
    if Path(out).exists() and not Path(out).is_dir():
        fail(f"--out {out}: exists and is not a folder")
    profile_path = Path(profile) if profile is not None else Path(out) / "profile.json"
    try:
        session, remarks = open_session(environment, profile_path, out=Path(out), model=model, runner=_trial_runner,
                                        parallel_pictures=True)
    except ProfileError as exc:
        fail(f"{exc}; the profile was left as it is (use another --profile to start afresh)")
    except OSError as exc:
        fail(f"profile {profile_path}: cannot be moved aside ({exc.strerror or exc})")
    try:
        with err_console.status("loading the sentence model ..."):
            session.load_model()
    except ModelError as exc:
        fail(str(exc))
    for remark in remarks:
        console.print(f"[yellow]note:[/] {escape(remark)}", soft_wrap=True)
    talk = Chat(session, console, echo=not sys.stdin.isatty(), table=summary_table)
    how = "interrupted"
    try:
        try:
            talk.trial()
        except OSError as exc:
            fail(f"cannot write to {out} or {profile_path} ({exc.strerror or exc})")
        console.print("Type a sentence about the obstacles, or /help.  /quit (or Ctrl-D) leaves.")
        how = talk.run(line_reader(Path(out) / "chat-history.txt"))
    except KeyboardInterrupt:
        how = "interrupted"
    finally:
        session.close()
        try:
            saved = session.save()
        except OSError as exc:
            err_console.print(f"[bold red]error:[/] profile {profile_path} not saved ({exc.strerror or exc})")
        else:
            console.print(f"\n{how}: profile saved to {escape(str(saved))}", soft_wrap=True)


@app.command()
def replay(
    prompts: Path = typer.Argument(..., help="Text file with one prompt per line (blank lines and # comments skipped)."),
    env: Optional[List[str]] = typer.Option(None, "--env", "-e", help=ENV_HELP + " Repeatable; default A."),
    profile: Optional[Path] = typer.Option(None, "--profile", "-p", help="Start from this profile's θ (read only)."),
    out: Path = typer.Option(DEFAULT_OUT, "--out", "-o", help="Folder for the pictures and report.md."),
    json_path: Optional[Path] = typer.Option(None, "--json", help="Also write every trial as JSON here."),
    model: Optional[str] = typer.Option(
        None, "--model", "-m", help="SentenceTransformer model folder or locally cached name (default: all-MiniLM-L6-v2)."
    ),
) -> None:
    """Replay a prompt file: Trial 1 without a prompt, then one trial per prompt, in each environment.

    θ is carried from prompt to prompt within an environment and starts afresh
    (at gamma0, or at --profile's θ) in each.  Everything is checked before the
    first trial runs; pictures and reports are written only at the end.
    """
    import dataclasses

    from rich.markup import escape

    from .interpreter import Interpreter, ModelError
    from .session import (PromptFileError, ProfileError, Session, markdown_report, read_profile,
                          read_prompt_file, trial_record, write_atomic)

    try:
        lines = read_prompt_file(prompts)
    except PromptFileError as exc:
        fail(str(exc))
    environments = []
    seen: dict[str, int] = {}
    for name in env or ["A"]:
        e = _load_env(name)
        seen[e.name] = seen.get(e.name, 0) + 1
        if seen[e.name] > 1:
            e = dataclasses.replace(e, name=f"{e.name}-{seen[e.name]}")
        environments.append(e)
    theta0 = None
    if profile is not None:
        try:
            theta0 = read_profile(profile)["theta"]
        except ProfileError as exc:
            fail(str(exc))
        for e in environments:
            if not any(t in theta0 for t in e.types):
                fail(f"profile {profile} is for obstacle types {', '.join(theta0)}; "
                     f"environment {e.name} has {', '.join(e.types)}")
    out = Path(out)
    for target in [out] + ([Path(json_path).parent] if json_path is not None else []):
        if target.exists() and not target.is_dir():
            fail(f"{target}: exists and is not a folder")
    if json_path is not None and Path(json_path).is_dir():
        fail(f"--json {json_path}: is a folder")
    interpreter = Interpreter(environments[0].types, model=model)
    try:
        with err_console.status("loading the sentence model ..."):
            interpreter.load()
    except ModelError as exc:
        fail(str(exc))

    runs = []
    for e in environments:
        session = Session(e, out=out, model=model, interpreter=interpreter, theta=theta0,
                          runner=_trial_runner, draw=False)
        console.print(f"[bold]Environment {escape(e.name)}[/]  ({escape(e.source)})")
        for note in session.notes:
            console.print(f"  [yellow]note:[/] {escape(note)}", soft_wrap=True)
        total = len(lines) + 1
        befores = [None]
        trial = session.run_trial()
        _replay_line(trial, total)
        for _, prompt in lines:
            change = session.prompt(prompt)
            befores.append({t: change.gamma_before[t] for t in e.types})
            trial = session.run_trial()
            _replay_line(trial, total)
        runs.append((session, e, befores))

    try:
        out.mkdir(parents=True, exist_ok=True)
        report_runs, records = [], []
        for session, e, befores in runs:
            pictures = session.draw_pictures()
            report_runs.append((e, session.current_trials, pictures))
            records.append({
                "environment": e.name,
                "source": e.source,
                "pictures": pictures,
                "trials": [trial_record(t, b) for t, b in zip(session.current_trials, befores)],
            })
        start = (f"θ started at profile `{profile}`." if profile is not None
                 else "θ started at each environment's gamma0.")
        report = write_atomic(out / "report.md", markdown_report(report_runs, out, str(prompts), start))
        if json_path is not None:
            payload = {"prompts": str(prompts), "environments": records}
            write_atomic(Path(json_path), json.dumps(payload, indent=1, ensure_ascii=False) + "\n")
    except OSError as exc:
        fail(f"cannot write the results ({exc.strerror or exc}: {getattr(exc, 'filename', '') or out})")
    for _, _, pictures in report_runs:
        for kind, path in pictures.items():
            console.print(f"{kind:9s} {escape(path)}")
    console.print(f"report    {escape(str(report))}")
    if json_path is not None:
        console.print(f"record    {escape(str(json_path))}")


def _replay_line(trial, total: int) -> None:
    from rich.markup import escape

    e = trial.episode
    gamma = "  ".join(f"{t}={g:.4g}" for t, g in trial.gamma.items())
    clear = "  ".join(f"{t} {c:.3f}" for t, c in e.min_clearance_by_type().items())
    prompt = f"“{escape(trial.prompt)}”" if trial.prompt else "(no prompt)"
    same = "  [yellow](θ unchanged)[/]" if trial.prompt is not None and not trial.changed else ""
    goal = "" if e.reached_goal else "  [red]goal not reached[/]"
    console.print(
        f"  Trial {trial.number}/{total} {prompt}: γ {gamma}{same} · {e.steps} steps{goal} · "
        f"min clearance {clear} · violations {e.barrier_violations}",
        soft_wrap=True,
    )


def _show_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """A library warning is one line of the terminal, not a source listing."""
    err_console.print(f"[yellow]warning:[/] {message}", soft_wrap=True, markup=True, highlight=False)


def main() -> None:
    import warnings

    warnings.showwarning = _show_warning
    try:
        app()
    except KeyboardInterrupt:
        err_console.print("interrupted")
        sys.exit(130)


if __name__ == "__main__":
    main()
