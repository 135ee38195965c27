"""``chatmpc interpret``: what sentences do to θ, without running the robot."""

from __future__ import annotations

import dataclasses
import sys
from typing import List, Optional

import typer

from .common import ENV_HELP, ENV_METAVAR, MODEL_HELP, UPDATE_CONSTANT_HELP, UPDATE_HELP, check_updater, console, \
    err_console, fail, load_env


def interpret(
    text: Optional[List[str]] = typer.Argument(
        None, metavar="[TEXT]",
        help="Prompts, one per argument. Without any, one prompt per line is read from standard input."
    ),
    env: str = typer.Option("A", "--env", "-e", metavar=ENV_METAVAR, help=ENV_HELP),
    model: Optional[str] = typer.Option(None, "--model", "-m", metavar="NAME|DIR", help=MODEL_HELP),
    update: Optional[str] = typer.Option(None, "--update", metavar="RULE", help=UPDATE_HELP),
    update_constant: Optional[float] = typer.Option(None, "--update-constant", metavar="D", help=UPDATE_CONSTANT_HELP),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON object per prompt instead of tables."),
) -> None:
    """Show how prompts change θ: the update marker and γ before and after.

    θ (and the updater's state) starts at the environment's gamma0 and is carried
    from one prompt to the next.  A reading the interpreter is unsure of is shown
    with the question the chat would ask, and not applied.
    """
    from rich.table import Table

    from ..files import json_text
    from ..inputs import iter_lines
    from ..interpreter import MAX_PROMPT_CHARS, Interpreter, ModelError, PromptError
    from ..terminal import shown

    updater = check_updater(update, update_constant)
    environment = load_env(env)
    constants = updater.constants(environment.update_constant, update_constant)
    interpreter = Interpreter(environment.types, model=model, aliases=environment.aliases)
    try:
        interpreter.load()
    except ModelError as exc:
        fail(str(exc))

    def prompts():
        if text:
            for k, item in enumerate(text, 1):
                yield f"prompt {k}", item, None
            return
        for k, raw in enumerate(iter_lines(sys.stdin.buffer), 1):
            if raw is None:
                yield f"line {k}", None, f"the prompt is too long (at most {MAX_PROMPT_CHARS} characters)"
                continue
            try:
                line = raw.decode("utf-8-sig" if k == 1 else "utf-8")
            except UnicodeDecodeError as exc:
                yield f"line {k}", None, f"not valid UTF-8 (byte {exc.start + 1})"
                continue
            if line.strip():
                yield f"line {k}", line, None

    theta = {t: float(environment.gamma0[t]) for t in environment.types}
    state: dict = {}
    failed = 0
    for where, prompt, problem in prompts():
        if problem is None:
            try:
                result = interpreter.interpret(prompt, theta, constants, mode=updater, state=state)
            except PromptError as exc:
                problem = str(exc)
        if problem is not None:
            failed += 1
            err_console.print(f"[bold red]error:[/] {where}: {shown(problem, 2000)}", soft_wrap=True)
            continue
        if result.question is not None:     # nobody to ask here: like replay, only confident readings apply
            reading = result
            result = result.unapplied(f"unsure, and not confirmed ({result.question})")
            result = dataclasses.replace(result, marker=dict(reading.marker))
        theta, state = dict(result.gamma_after), dict(result.state)
        if as_json:
            sys.stdout.write(json_text(result.as_dict(), indent=None) + "\n")
            sys.stdout.flush()
            continue
        console.print(f"[bold]> {shown(result.prompt, None)}[/]", soft_wrap=True)
        table = Table(show_edge=False, box=None, padding=(0, 2))
        table.add_column("type")
        table.add_column("marker", justify="right")
        table.add_column("gamma before", justify="right")
        table.add_column("gamma after", justify="right")
        for t in environment.types:
            s = result.marker[t]
            sign = {-1: "[red]-1[/]", 0: "0", 1: "[green]+1[/]"}[s]
            table.add_row(shown(t), sign, f"{result.gamma_before[t]:.4g}", f"{result.gamma_after[t]:.4g}")
        console.print(table, markup=True)
        if result.question is not None:
            console.print(f"  [yellow]would ask:[/] {shown(result.question, None)} (confidence "
                          f"{result.confidence:.2f}; not applied)", soft_wrap=True)
        console.print(f"  [dim]{shown(result.note, None)}[/]", soft_wrap=True)
    if failed:
        raise typer.Exit(1)


