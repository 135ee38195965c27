"""``chatmpc replay``: the personalization loop from a prompt file, in each environment."""

from __future__ import annotations

import json
from pathlib import Path
from typing import List, Optional

import typer

from .common import DEFAULT_OUT, ENV_HELP, ENV_METAVAR, MODEL_HELP, UPDATE_CONSTANT_HELP, UPDATE_HELP, check_updater, \
    console, err_console, fail, load_env, trial_runner


def replay(
    prompts: Path = typer.Argument(..., metavar="PROMPT_FILE",
                                   help="Text file with one prompt per line (blank lines and # comments skipped)."),
    env: Optional[List[str]] = typer.Option(None, "--env", "-e", metavar=ENV_METAVAR,
                                            help=ENV_HELP + " Repeatable; default A."),
    profile: Optional[Path] = typer.Option(None, "--profile", "-p", metavar="FILE",
                                           help="Start from this profile's θ (read only)."),
    out: Path = typer.Option(DEFAULT_OUT, "--out", "-o", metavar="DIR", help="Folder for the pictures and report.md."),
    json_path: Optional[Path] = typer.Option(None, "--json", metavar="PATH",
                                             help="Also write every trial as JSON here."),
    model: Optional[str] = typer.Option(None, "--model", "-m", metavar="NAME|DIR", help=MODEL_HELP),
    update: Optional[str] = typer.Option(None, "--update", metavar="RULE", help=UPDATE_HELP),
    update_constant: Optional[float] = typer.Option(None, "--update-constant", metavar="D", help=UPDATE_CONSTANT_HELP),
) -> None:
    """Replay a prompt file: Trial 1 without a prompt, then one trial per prompt, in each environment.

    θ is carried from prompt to prompt within an environment and starts afresh
    (at gamma0, or at --profile's θ) in each.  Everything is checked before the
    first trial runs; pictures and reports are written only at the end.
    """
    import dataclasses

    from rich.markup import escape

    from ..files import slug, write_atomic
    from ..interpreter import Interpreter, ModelError
    from ..profile import ProfileError, read_profile
    from ..replay import PromptFileError, markdown_report, read_prompt_file, replay_environment, trial_record
    from ..session import Session

    updater = check_updater(update, update_constant)
    try:
        lines = read_prompt_file(prompts)
    except PromptFileError as exc:
        fail(str(exc))
    environments = []
    seen: dict[str, int] = {}
    for name in env or ["A"]:
        e = load_env(name)
        seen[e.name] = seen.get(e.name, 0) + 1
        if seen[e.name] > 1:
            e = dataclasses.replace(e, name=f"{e.name}-{seen[e.name]}")
        environments.append(e)
    theta0 = None
    if profile is not None:
        try:
            theta0 = read_profile(profile).theta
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
                          runner=trial_runner, draw=False, picture_tag=f"replay-{slug(Path(prompts).stem)}-",
                          updater=updater.name, update_constant=update_constant)
        console.print(f"[bold]Environment {escape(e.name)}[/]  ({escape(e.source)})")
        for note in session.notes:
            console.print(f"  [yellow]note:[/] {escape(note)}", soft_wrap=True)
        total = len(lines) + 1
        befores = replay_environment(session, lines,
                                     on_trial=lambda trial, s=session: _replay_line(trial, total, s))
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


def _replay_line(trial, total: int, session=None) -> None:
    from rich.markup import escape

    from ..outcome import session_lines
    from ..terminal import shown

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
    if session is not None:
        for line in session_lines(session, trial.outcome):
            console.print(f"    {shown(line, None)}", soft_wrap=True)


