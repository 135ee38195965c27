"""``chatmpc run``: one episode from start to goal, its summary and its picture."""

from __future__ import annotations

from pathlib import Path
from typing import List, Optional

import typer

from ..terminal import counted
from ..theta import BOUNDS_TEXT
from .common import DEFAULT_OUT, ENV_HELP, ENV_METAVAR, UsageError, check_out_file, check_out_folder, err_console, \
    fail, load_env, parse_gamma_options, relative, report_console, run_with_progress, \
    summary_table, write_failed, write_json


def run(
    env: str = typer.Option("A", "--env", "-e", metavar=ENV_METAVAR, help=ENV_HELP),
    gamma: Optional[List[str]] = typer.Option(
        None, "--gamma", "-g", metavar="TYPE=VALUE",
        help=f"Barrier rate γ of one obstacle type, in {BOUNDS_TEXT} (type names in any case); repeatable, "
             "once per type."
    ),
    out: Path = typer.Option(DEFAULT_OUT, "--out", "-o", metavar="DIR", help="Folder for the picture."),
    json_path: Optional[Path] = typer.Option(
        None, "--json", metavar="PATH", help="Also write the episode record as JSON here ('-': standard output, "
        "the summary then goes to standard error)."),
    strict: bool = typer.Option(False, "--strict", help="Exit with status 1 when the robot does not reach the goal "
                                "or enters an obstacle's margin."),
) -> None:
    """Run one episode from start to goal and draw it.

    The picture is named by the environment and the γ of the run (run-A-vase0.2-toy0.4.png),
    so runs with other γ never overwrite it.
    """
    from ..environment import ConfigError

    environment = load_env(env)
    from ..episode import gamma_for
    from ..pictures import run_picture_path

    try:
        gammas = gamma_for(environment, parse_gamma_options(gamma, environment.types))
    except (UsageError, ConfigError) as exc:
        fail(str(exc))
    check_out_folder("--out", out)
    picture = check_out_file("--out", run_picture_path(Path(out), environment, gammas), streams=False)
    check_out_file("--json", json_path)
    try:
        episode = run_with_progress(environment, gammas, label="Running")
    except KeyboardInterrupt:
        err_console.print("interrupted: the episode was stopped before its end; nothing was written")
        raise typer.Exit(130) from None
    failed = _report(environment, episode, picture, json_path)
    if not episode.reached_goal:
        err_console.print(f"[bold red]goal not reached[/] within max_steps ({episode.steps} steps)"
                          + ("" if strict else "; --strict makes this exit with status 1"), soft_wrap=True)
    inside = episode.steps_inside_margin
    if inside:
        err_console.print(f"[bold red]inside a margin[/] at {counted(inside, 'state')} (h < 0): no safe input existed there"
                          + ("" if strict else "; --strict makes this exit with status 1"), soft_wrap=True)
    if failed:
        fail("; ".join(failed), code=1)
    if strict and (not episode.reached_goal or inside):
        raise typer.Exit(1)


def _report(environment, episode, picture: Path, json_path: Optional[Path]) -> list[str]:
    """Write the record and the picture, print the summary and what was written; return what failed."""
    from ..pictures import draw_run

    say = report_console(json_path)
    failed, written = [], []
    if json_path is not None:
        try:
            write_json(json_path, episode.to_dict())
            written.append(f"record:  {relative(json_path)}")
        except OSError as exc:
            failed.append(write_failed("--json", json_path, exc))
    try:
        draw_run(environment, episode, picture.parent, path=picture)
        written.insert(0, f"picture: {relative(picture)}")
    except OSError as exc:
        failed.append(write_failed("picture", picture, exc))
    say.print(summary_table(environment, episode))
    for line in written:
        say.print(line)
    return failed
