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

def _plain_arguments() -> None:
    """Help without type placeholders: typer writes ``<path>`` and ``<list[str]>`` beside every
    argument whatever its settings, and ``{NAME}`` in the usage line; show the metavar alone."""
    try:
        from typer.core import TyperArgument

        TyperArgument.display_type_rich = lambda self, ctx: None
        TyperArgument._usage_display_name = lambda self: self.display_name_raw + ("..." if self.nargs != 1 else "")
    except (ImportError, AttributeError):  # another typer: its own help is fine too
        pass


_plain_arguments()

app = typer.Typer(
    name="chatmpc",
    help="ChatMPC: personalize an MPC-CBF robot controller through plain-language chat.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,          # plain help: no <bool>, <list[str]> placeholders
)


def _version(value: bool) -> None:
    if value:
        from .. import __version__

        console.print(f"chatmpc {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(False, "--version", help="Show the version and exit.", is_eager=True,
                                 callback=_version, expose_value=True),
) -> None:
    """ChatMPC: personalize an MPC-CBF robot controller through plain-language chat."""


app.command("run")(run.run)
app.command("interpret")(interpret.interpret)
app.command("chat")(chat.chat)
app.command("replay")(replay.replay)
app.command("study")(study.study)


def _show_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """A library warning is one line of the terminal, not a source listing."""
    err_console.print(f"[yellow]warning:[/] {message}", soft_wrap=True, highlight=False)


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
