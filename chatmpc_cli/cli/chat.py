"""``chatmpc chat``: the personalization loop at the terminal."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Optional

import typer

from .common import DEFAULT_OUT, ENV_HELP, MODEL_HELP, UPDATE_CONSTANT_HELP, UPDATE_HELP, check_updater, console, \
    err_console, fail, load_env, summary_table, trial_runner


def chat(
    env: str = typer.Option("A", "--env", "-e", help=ENV_HELP),
    profile: Optional[Path] = typer.Option(
        None, "--profile", "-p", help="JSON profile with θ and its history (default: OUT/profile.json); resumed if it exists."
    ),
    out: Path = typer.Option(DEFAULT_OUT, "--out", "-o", help="Folder for the pictures (and the default profile)."),
    model: Optional[str] = typer.Option(None, "--model", "-m", help=MODEL_HELP),
    update: Optional[str] = typer.Option(None, "--update", help=UPDATE_HELP),
    update_constant: Optional[float] = typer.Option(None, "--update-constant", help=UPDATE_CONSTANT_HELP),
) -> None:
    """Personalize the controller by chatting: each sentence updates θ and the robot drives again.

    Trial 1 runs with the current θ; then type sentences or /help for the commands.
    """
    from rich.markup import escape

    from ..chat import Chat, line_reader
    from ..interpreter import ModelError
    from ..profile import ProfileError
    from ..session import open_session

    updater = check_updater(update, update_constant)
    environment = load_env(env)
    if Path(out).exists() and not Path(out).is_dir():
        fail(f"--out {out}: exists and is not a folder")
    profile_path = Path(profile) if profile is not None else Path(out) / "profile.json"
    try:
        session, remarks = open_session(environment, profile_path, out=Path(out), model=model, runner=trial_runner,
                                        parallel_pictures=True, updater=updater.name,
                                        update_constant=update_constant)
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


