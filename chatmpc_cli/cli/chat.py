"""``chatmpc chat``: the personalization loop at the terminal."""

from __future__ import annotations

import os
import sys
from datetime import datetime
from pathlib import Path
from typing import Optional

import typer

from ..files import reason
from .common import DEFAULT_OUT, ENV_HELP, ENV_METAVAR, MODEL_HELP, UPDATE_CONSTANT_HELP, UPDATE_HELP, check_out_file, \
    check_out_folder, check_updater, console, err_console, fail, load_env, relative, trial_runner

PICTURE_TIMEOUT = 60.0      # seconds the chat waits at exit for its last pictures


def chat(
    env: str = typer.Option("A", "--env", "-e", metavar=ENV_METAVAR, help=ENV_HELP),
    profile: Optional[Path] = typer.Option(
        None, "--profile", "-p", metavar="FILE",
        help="JSON profile with θ and its history (default: OUT/profile.json); resumed if it exists."
    ),
    out: Path = typer.Option(DEFAULT_OUT, "--out", "-o", metavar="DIR",
                             help="Folder for the profile and, in a folder of this session, the pictures."),
    model: Optional[str] = typer.Option(None, "--model", "-m", metavar="NAME|DIR", help=MODEL_HELP),
    preview: bool = typer.Option(True, "--preview/--no-preview",
                                 help="Draw a small map of the trials in the terminal after each turn "
                                      "(only when the output is a terminal)."),
    update: Optional[str] = typer.Option(None, "--update", metavar="RULE", help=UPDATE_HELP),
    update_constant: Optional[float] = typer.Option(None, "--update-constant", metavar="D", help=UPDATE_CONSTANT_HELP),
) -> None:
    """Personalize the controller by chatting: each sentence updates θ and the robot drives again.

    Trial 1 runs with the current θ; then type sentences or /help for the commands.
    The pictures of a session go to OUT/chat-DATE-TIME/, so no session overwrites another's.
    """
    from ..terminal import shown

    updater = check_updater(update, update_constant)
    environment = load_env(env)
    profile_path = Path(profile) if profile is not None else Path(out) / "profile.json"
    _check(Path(out), profile_path, model)
    lock = _lock(profile_path)
    try:
        session, remarks = _open(environment, profile_path, Path(out), model, updater, update_constant)
        for remark in remarks:
            console.print(f"[yellow]note:[/] {shown(remark, 400)}", soft_wrap=True)
        code, loading = _talk(session, Path(out), profile_path, preview)
    finally:
        lock.release()
    if loading:           # a model half imported: leave without waiting for its thread
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)
    if code:
        raise typer.Exit(code)


def _check(out: Path, profile_path: Path, model: str | None) -> None:
    """The options that can be checked before any work."""
    from ..interpreter import ModelError
    from ..interpreter.embedding import resolve_model

    check_out_folder("--out", out)
    check_out_file("--profile", profile_path, streams=False)
    try:
        resolve_model(model)
    except ModelError as exc:
        fail(str(exc))


def _lock(profile_path: Path):
    """One chat per profile: a second one is refused, naming the first."""
    from ..profile import ProfileError, ProfileLock

    lock = ProfileLock(profile_path, "chatmpc chat")
    try:
        lock.acquire()
    except ProfileError as exc:
        fail(str(exc))
    except OSError as exc:
        fail(f"--profile {profile_path}: cannot be locked ({reason(exc)})")
    return lock


def _open(environment, profile_path: Path, out: Path, model: str | None, updater,
          update_constant: float | None):
    from ..profile import ProfileError
    from ..session import open_session

    try:
        return open_session(environment, profile_path, out=_session_folder(out), model=model,
                            runner=trial_runner, parallel_pictures=True, updater=updater.name,
                            update_constant=update_constant)
    except ProfileError as exc:
        fail(f"{exc}; the profile was left as it is (use another --profile to start afresh)")
    except OSError as exc:
        fail(f"profile {profile_path}: cannot be moved aside ({reason(exc)})")


def _talk(session, out: Path, profile_path: Path, preview: bool) -> tuple[int, bool]:
    """Trial 1, then the lines typed until the chat ends, however it ends; the exit status and
    whether the model is still loading."""
    from ..chat import Chat
    from ..chat_input import Leave, ModelLoader, is_terminal, leave_on_signals, line_reader
    from ..interpreter import ModelError
    from ..terminal import shown

    terminal = is_terminal()
    loader = ModelLoader(session)
    talk = Chat(session, console, echo=not sys.stdin.isatty(), preview=preview and terminal, loader=loader)
    leave_on_signals()
    how, code, unsaved = "interrupted", 0, 0
    try:
        talk.trial()
        console.print("Type a sentence about the obstacles, or /help.  /quit (or Ctrl-D) leaves.")
        loader.start()
        how = talk.run(line_reader(out / "chat-history.txt"), on_interrupt=lambda: terminal)
    except KeyboardInterrupt:
        how = "interrupted"
    except Leave as exc:
        how, code = exc.name, 128 + exc.number
    except ModelError as exc:
        err_console.print(f"[bold red]error:[/] {shown(str(exc), 400)}", soft_wrap=True)
        how, code = "no sentence model", 2
    finally:
        unsaved = _finish(session, how, profile_path)
    return code or unsaved, loader.loading


def _session_folder(out: Path) -> Path:
    """``OUT/chat-20260101-093000`` (``-2``, ``-3``, ... when two sessions start in the same second)."""
    stamp = datetime.now().strftime("chat-%Y%m%d-%H%M%S")
    for n in range(1, 1000):
        folder = out / (stamp if n == 1 else f"{stamp}-{n}")
        if not folder.exists():
            return folder
    return out / stamp


def _finish(session, how: str, profile_path: Path) -> int:
    """Write the last pictures and save the profile, however the chat ended; quietly if the terminal is gone.
    Returns 1 when the profile could not be saved (its θ is printed, so nothing is lost), else 0."""
    import signal

    from ..terminal import shown

    signal.signal(signal.SIGINT, signal.SIG_IGN)      # nothing interrupts the last writes
    worker = session.picture_worker
    code = 0
    try:
        waiting = worker is not None and worker.pending()
        if waiting:
            with err_console.status("writing the last pictures ..."):
                drawn = session.close(PICTURE_TIMEOUT)
        else:
            drawn = session.close(PICTURE_TIMEOUT)
        try:
            saved = session.save()
        except OSError as exc:
            theta = "  ".join(f"{t}={g:.6g}" for t, g in session.theta.items())
            _print(f"[bold red]error:[/] profile {relative(profile_path)} not saved ({shown(reason(exc))}); "
                   f"θ was {shown(theta, None)}", err=True)
            code = 1
        for warning in session.warnings:          # a save that worked after failed ones says so
            _print(f"[yellow]note:[/] {shown(warning, 400)}")
        session.warnings.clear()
        if not code:
            _print(f"\n{how}: profile saved to {relative(saved)}" if saved else f"\n{how}")
        if not drawn:
            _print("[yellow]note:[/] some pictures were not finished in time", err=True)
    finally:
        signal.signal(signal.SIGINT, signal.default_int_handler)
    return code


def _print(text: str, err: bool = False) -> None:
    try:
        (err_console if err else console).print(text, soft_wrap=True)
    except OSError:       # the terminal hung up: the profile is saved all the same
        pass
