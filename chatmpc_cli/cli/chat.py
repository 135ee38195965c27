"""``chatmpc chat``: the personalization loop at the terminal."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Optional

import typer

from ..files import reason
from .common import DEFAULT_OUT, ENV_HELP, MODEL_HELP, check_out_file, check_out_folder, console, err_console, fail, \
    load_env, summary_table, trial_runner


def chat(
    env: str = typer.Option("A", "--env", "-e", help=ENV_HELP),
    profile: Optional[Path] = typer.Option(
        None, "--profile", "-p", help="JSON profile with θ and its history (default: OUT/profile.json); resumed if it exists."
    ),
    out: Path = typer.Option(DEFAULT_OUT, "--out", "-o", help="Folder for the pictures (and the default profile)."),
    model: Optional[str] = typer.Option(None, "--model", "-m", help=MODEL_HELP),
) -> None:
    """Personalize the controller by chatting: each sentence updates θ and the robot drives again.

    Trial 1 runs with the current θ; then type sentences or /help for the commands.
    """
    from ..profile import ProfileError, ProfileLock

    environment = load_env(env)
    check_out_folder("--out", out)
    profile_path = Path(profile) if profile is not None else Path(out) / "profile.json"
    check_out_file("--profile", profile_path, streams=False)
    lock = ProfileLock(profile_path, "chatmpc chat")
    try:
        lock.acquire()
    except ProfileError as exc:
        fail(str(exc))
    except OSError as exc:
        fail(f"--profile {profile_path}: cannot be locked ({reason(exc)})")
    try:
        _chat(environment, profile_path, Path(out), model)
    finally:
        lock.release()


def _chat(environment, profile_path: Path, out: Path, model) -> None:
    from ..chat import Chat, line_reader
    from ..interpreter import ModelError
    from ..profile import ProfileError
    from ..session import open_session
    from ..terminal import shown

    try:
        session, remarks = open_session(environment, profile_path, out=out, model=model, runner=trial_runner,
                                        parallel_pictures=True)
    except ProfileError as exc:
        fail(f"{exc}; the profile was left as it is (use another --profile to start afresh)")
    except OSError as exc:
        fail(f"profile {profile_path}: cannot be moved aside ({reason(exc)})")
    try:
        with err_console.status("loading the sentence model ..."):
            session.load_model()
    except ModelError as exc:
        fail(str(exc))
    for remark in remarks:
        console.print(f"[yellow]note:[/] {shown(remark, None)}", soft_wrap=True)
    talk = Chat(session, console, echo=not sys.stdin.isatty(), table=summary_table)
    how = "interrupted"
    try:
        talk.trial()
        console.print("Type a sentence about the obstacles, or /help.  /quit (or Ctrl-D) leaves.")
        how = talk.run(line_reader(out / "chat-history.txt"))
    except KeyboardInterrupt:
        how = "interrupted"
    finally:
        session.close()
        try:
            saved = session.save()
        except OSError as exc:
            theta = "  ".join(f"{t}={g:.6g}" for t, g in session.theta.items())
            fail(f"profile {profile_path} not saved ({reason(exc)}); θ was {theta}", code=1)
        else:
            console.print(f"\n{how}: profile saved to {shown(saved, None)}", soft_wrap=True)
