"""``chatmpc run``: one episode from start to goal, its summary and its picture."""

from __future__ import annotations

from pathlib import Path
from typing import List, Optional

import typer

from .common import DEFAULT_OUT, ENV_HELP, UsageError, console, fail, load_env, parse_gamma_options, \
    run_with_progress, summary_table, write_json


def run(
    env: str = typer.Option("A", "--env", "-e", help=ENV_HELP),
    gamma: Optional[List[str]] = typer.Option(
        None, "--gamma", "-g", help="Barrier rate of one obstacle type, TYPE=VALUE in (0, 1]; repeatable."
    ),
    out: Path = typer.Option(DEFAULT_OUT, "--out", "-o", help="Folder for the picture."),
    json_path: Optional[Path] = typer.Option(None, "--json", help="Also write the episode record as JSON here."),
) -> None:
    """Run one episode from start to goal and draw it."""
    from ..environment import ConfigError
    from ..episode import gamma_for

    environment = load_env(env)
    try:
        gammas = gamma_for(environment, parse_gamma_options(gamma))
    except (UsageError, ConfigError) as exc:
        fail(str(exc))
    episode = run_with_progress(environment, gammas, label="Running")
    from ..files import slug
    from ..render import plot_map

    picture = plot_map(environment, [episode], Path(out) / f"run-{slug(environment.name)}.png")
    console.print(summary_table(environment, episode))
    console.print(f"picture: {picture}")
    if json_path is not None:
        write_json(json_path, episode.to_dict())
        console.print(f"record:  {json_path}")


