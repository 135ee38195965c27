"""``chatmpc run``: one episode from start to goal, its summary and its picture."""

from __future__ import annotations

from pathlib import Path
from typing import List, Optional

import typer

from ..theta import BOUNDS_TEXT
from .common import DEFAULT_OUT, ENV_HELP, ENV_METAVAR, UsageError, console, err_console, fail, import_controller, \
    load_env, parse_gamma_options, relative, run_with_progress, summary_table, write_json


def run(
    env: str = typer.Option("A", "--env", "-e", metavar=ENV_METAVAR, help=ENV_HELP),
    gamma: Optional[List[str]] = typer.Option(
        None, "--gamma", "-g", metavar="TYPE=VALUE",
        help=f"Barrier rate γ of one obstacle type, in {BOUNDS_TEXT} (type names in any case); repeatable, "
             "once per type."
    ),
    out: Path = typer.Option(DEFAULT_OUT, "--out", "-o", metavar="DIR", help="Folder for the picture."),
    json_path: Optional[Path] = typer.Option(None, "--json", metavar="PATH",
                                             help="Also write the episode record as JSON here."),
    strict: bool = typer.Option(False, "--strict", help="Exit with status 1 when the robot does not reach the goal."),
) -> None:
    """Run one episode from start to goal and draw it.

    The picture is named by the environment and the γ of the run (run-A-vase0.2-toy0.4.png),
    so runs with other γ never overwrite it.
    """
    from ..environment import ConfigError

    environment = load_env(env)
    import_controller()
    from ..episode import gamma_for

    try:
        gammas = gamma_for(environment, parse_gamma_options(gamma, environment.types))
    except (UsageError, ConfigError) as exc:
        fail(str(exc))
    episode = run_with_progress(environment, gammas, label="Running")
    from ..pictures import draw_run

    picture = draw_run(environment, episode, Path(out))
    console.print(summary_table(environment, episode))
    console.print(f"picture: {relative(picture)}")
    if json_path is not None:
        write_json(json_path, episode.to_dict())
        console.print(f"record:  {relative(json_path)}")
    if not episode.reached_goal:
        err_console.print(f"[bold red]goal not reached[/] within max_steps ({episode.steps} steps)"
                          + ("" if strict else "; --strict makes this exit with status 1"), soft_wrap=True)
        if strict:
            raise typer.Exit(1)
