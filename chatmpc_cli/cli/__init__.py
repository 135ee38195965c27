"""The command line: ``chatmpc run``, ``interpret``, ``chat``, ``replay`` and ``study``.

Commands are thin: they parse options, call the library, and print with rich.
Each lives in a module of its name; heavy imports (cvxpy, matplotlib, torch)
happen inside the commands that need them.
"""

from __future__ import annotations

import sys

import typer

from . import chat, interpret, replay, run, study
from .common import console, err_console

app = typer.Typer(
    name="chatmpc",
    help="ChatMPC: personalize an MPC-CBF robot controller through plain-language chat.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


@app.callback()
def _root(
    version: bool = typer.Option(False, "--version", help="Show the version and exit.", is_eager=True),
) -> None:
    """ChatMPC: personalize an MPC-CBF robot controller through plain-language chat."""
    if version:
        from .. import __version__

        console.print(f"chatmpc {__version__}")
        raise typer.Exit()


app.command("run")(run.run)
app.command("interpret")(interpret.interpret)
app.command("chat")(chat.chat)
app.command("replay")(replay.replay)
app.command("study")(study.study)


def main() -> None:
    try:
        app()
    except KeyboardInterrupt:
        err_console.print("interrupted")
        sys.exit(130)


if __name__ == "__main__":
    main()
