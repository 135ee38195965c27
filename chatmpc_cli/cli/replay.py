"""``chatmpc replay``: the personalization loop from a prompt file, in each environment.

The command and its checks, all made before the first trial runs (the prompt
file, every /set and /env line, the profile, the output paths, the progress
file); the run itself is ``replay_run.py``'s."""

from __future__ import annotations

from pathlib import Path
from typing import List, Optional

import typer

from .common import DEFAULT_OUT, ENV_HELP, ENV_METAVAR, MODEL_HELP, UPDATE_CONSTANT_HELP, UPDATE_HELP, check_out_file, \
    check_out_folder, check_updater, err_console, fail, load_env, report_console, write_failed


def replay(
    prompts: Path = typer.Argument(..., metavar="PROMPT_FILE",
                                   help="Text file with one prompt per line (blank lines and # comments skipped; "
                                   "/set, /env, /undo and /reset lines are commands)."),
    env: Optional[List[str]] = typer.Option(None, "--env", "-e", metavar=ENV_METAVAR,
                                            help=ENV_HELP + " Repeatable; default A."),
    profile: Optional[Path] = typer.Option(None, "--profile", "-p", metavar="FILE",
                                           help="Start from this profile's θ (read only)."),
    out: Path = typer.Option(DEFAULT_OUT, "--out", "-o", metavar="DIR", help="Folder for the pictures and report.md."),
    json_path: Optional[Path] = typer.Option(
        None, "--json", metavar="PATH", help="Also write every trial as JSON here ('-': standard output, the rest "
        "then goes to standard error)."),
    model: Optional[str] = typer.Option(None, "--model", "-m", metavar="NAME|DIR", help=MODEL_HELP),
    resume: bool = typer.Option(False, "--resume", help="Carry on an interrupted replay of the same prompts from "
                                "its last finished trial (kept in OUT/replay-progress.jsonl)."),
    update: Optional[str] = typer.Option(None, "--update", metavar="RULE", help=UPDATE_HELP),
    update_constant: Optional[float] = typer.Option(None, "--update-constant", metavar="D", help=UPDATE_CONSTANT_HELP),
) -> None:
    """Replay a prompt file: Trial 1 without a prompt, then one trial per line, in each environment.

    θ is carried from line to line within an environment and starts afresh (at
    gamma0, or at --profile's θ) in each.  Everything is checked before the first
    trial runs; each trial is recorded as it ends, so an interrupted replay keeps
    what it finished and --resume carries on.
    """
    from ..environment_file import load_environment
    from ..progress import PROGRESS_NAME, fingerprint
    from .replay_run import ReplayRun, picture_tag

    updater = check_updater(update, update_constant)
    lines = _read_lines(prompts)
    environments = _environments(env or ["A"])
    visited = _check_lines(prompts, lines, environments)
    theta0, start = _start_theta(profile, environments)
    out = check_out_folder("--out", out)
    for path in [out / "report.md", out / PROGRESS_NAME] + _picture_files(out, visited, picture_tag(prompts)):
        check_out_file("--out", path, streams=False)
    check_out_file("--json", json_path)
    if not resume and (out / PROGRESS_NAME).exists():
        fail(f"{out / PROGRESS_NAME} holds the finished trials of an interrupted replay: add --resume to carry "
             "on, or remove the file to start afresh")
    header = {**fingerprint(Path(prompts).resolve(), [e.source for e in environments], theta0, model),
              "updater": updater.name, "update_constant": update_constant}
    needs_model = any(line.command is None for line in lines)        # commands alone need no sentence model
    interpreter = _interpreter(environments[0].types, model) if needs_model else None
    out.mkdir(parents=True, exist_ok=True)
    progress = _progress(out / PROGRESS_NAME, header, resume, report_console(json_path))
    run = ReplayRun(lines, out, json_path, prompts, profile, progress, report_console(json_path), model,
                    (updater.name, update_constant))
    try:
        for i, e in enumerate(environments):
            run.environment(i, e, interpreter, start[i], load_environment)
        run.finish()                # a Ctrl-C while the pictures are drawn keeps the trials too
    except KeyboardInterrupt:
        run.interrupted()


def _read_lines(prompts: Path):
    from ..replay import PromptFileError, read_prompt_file

    try:
        return read_prompt_file(prompts)
    except PromptFileError as exc:
        fail(str(exc))


def _environments(names: List[str]):
    import dataclasses

    environments, seen = [], {}
    for name in names:
        e = load_env(name)
        seen[e.name] = seen.get(e.name, 0) + 1
        if seen[e.name] > 1:
            e = dataclasses.replace(e, name=f"{e.name}-{seen[e.name]}")
        environments.append(e)
    return environments


def _check_lines(prompts: Path, lines, environments):
    """Every /set and /env line, in every environment, before anything runs; the environments visited."""
    from ..environment import ConfigError
    from ..environment_file import load_environment
    from ..replay import PromptFileError, check_lines

    visited = {e.name: e for e in environments}
    loaded = {}

    def loader(name):
        if name not in loaded:
            loaded[name] = load_environment(name)
            visited.setdefault(loaded[name].name, loaded[name])
        return loaded[name]

    for e in environments:
        try:
            check_lines(prompts, lines, e, loader)
        except (PromptFileError, ConfigError) as exc:
            fail(str(exc))
    return list(visited.values())


def _start_theta(profile: Optional[Path], environments):
    """The profile's θ, as read, and θ per environment as a chat would resume it: the same
    checks (``read_profile``, ``resume_profile``), a profile the chat would move aside as
    corrupt refused here, untouched (replay only reads it)."""
    from ..profile import ProfileError, read_profile, resume_profile

    if profile is None:
        return None, [None] * len(environments)
    try:
        read = read_profile(profile)
        return read.theta, [resume_profile(read, profile, e).theta for e in environments]
    except ProfileError as exc:
        kept = "; replay only reads it, so it is left as it is" if exc.action == "backup" else ""
        fail(f"{exc}{kept}")


def _picture_files(out: Path, environments, tag: str) -> list[Path]:
    from ..pictures import picture_paths

    return [p for e in environments for p in picture_paths(out, e, tag).values()]


def _progress(path: Path, header: dict, resume: bool, say):
    from ..progress import Progress, ResumeError
    from ..terminal import shown

    try:
        if resume and path.exists():
            progress = Progress.resume(path, header)
            say.print(f"resuming: {len(progress.done)} finished trials in {shown(path)}", soft_wrap=True)
            return progress
        if resume:
            say.print(f"nothing to resume ({shown(path)} is not there): replaying from the start", soft_wrap=True)
        return Progress.start(path, header)
    except ResumeError as exc:
        fail(str(exc))
    except OSError as exc:
        fail(write_failed("progress file", path, exc))


def _interpreter(types, model):
    from ..interpreter import Interpreter, ModelError

    interpreter = Interpreter(types, model=model)
    try:
        with err_console.status("loading the sentence model ..."):
            interpreter.load()
    except ModelError as exc:
        fail(str(exc))
    return interpreter
