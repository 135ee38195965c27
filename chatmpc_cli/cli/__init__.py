"""The command line: ``chatmpc run``, ``interpret``, ``chat``, ``replay`` and ``study``.

Commands are thin: they parse options, call the library, and print with rich.
Each lives in a module of its name; heavy imports (cvxpy, matplotlib, torch)
happen inside the commands that need them.
"""

from __future__ import annotations

import sys

import typer
from typer.core import TyperGroup

try:
    from typer._click import exceptions as _click     # typer carries its own click since 0.25
    from typer.exceptions import Abort as _Abort      # ... and its Abort lives in typer itself
except ImportError:  # an older typer on the click package
    from click import exceptions as _click
    from click.exceptions import Abort as _Abort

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

_NO_ARGS = getattr(_click, "NoArgsIsHelpError", ())    # click < 8.2 exits 0 with the help instead


class _OneLineErrors(TyperGroup):
    """click's own errors (a misspelt option, a missing value) as one line naming the
    command, like every other error of the tool, not click's usage block."""

    def main(self, args=None, prog_name=None, complete_var=None, standalone_mode=True, **extra):
        if not standalone_mode:
            return super().main(args, prog_name, complete_var, standalone_mode=False, **extra)
        try:
            rv = super().main(args, prog_name, complete_var, standalone_mode=False, **extra)
        except _NO_ARGS as exc:
            exc.show()
            sys.exit(exc.exit_code)
        except _click.UsageError as exc:
            where = self._where(exc, sys.argv[1:] if args is None else list(args))
            err_console.print(f"error: {where}: {exc.format_message().rstrip('.')}; see '{where} --help'",
                              soft_wrap=True, highlight=False, markup=False)
            sys.exit(exc.exit_code)
        except _click.ClickException as exc:
            err_console.print(f"error: {exc.format_message()}", soft_wrap=True, highlight=False, markup=False)
            sys.exit(exc.exit_code)
        except _Abort:
            err_console.print("interrupted")
            sys.exit(130)
        sys.exit(rv if isinstance(rv, int) else 0)

    def _where(self, exc, args) -> str:
        """The command an error is about: its context's, else the command named first."""
        if exc.ctx is not None and exc.ctx.command is not self:
            return exc.ctx.command_path
        first = next((a for a in args if not a.startswith("-")), None)
        return f"chatmpc {first}" if first in self.commands else "chatmpc"


app = typer.Typer(
    cls=_OneLineErrors,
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
