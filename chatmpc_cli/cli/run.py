"""``chatmpc run``: one episode from start to goal, its summary and its picture."""

from __future__ import annotations

from pathlib import Path
from typing import List, Optional

import typer

from .common import DEFAULT_OUT, ENV_HELP, UsageError, check_out_file, check_out_folder, err_console, fail, \
    load_env, parse_gamma_options, report_console, run_with_progress, summary_table, write_failed, write_json


def run(
    env: str = typer.Option("A", "--env", "-e", help=ENV_HELP),
    gamma: Optional[List[str]] = typer.Option(
        None, "--gamma", "-g", help="Barrier rate of one obstacle type, TYPE=VALUE in (0, 1]; repeatable."
    ),
    out: Path = typer.Option(DEFAULT_OUT, "--out", "-o", help="Folder for the picture."),
    json_path: Optional[Path] = typer.Option(
        None, "--json", help="Also write the episode record as JSON here ('-': standard output, the summary then "
        "goes to standard error)."),
) -> None:
    """Run one episode from start to goal and draw it."""
    from ..environment import ConfigError
    from ..episode import gamma_for
    from ..files import slug
    from ..terminal import shown

    environment = load_env(env)
    try:
        gammas = gamma_for(environment, parse_gamma_options(gamma))
    except (UsageError, ConfigError) as exc:
        fail(str(exc))
    check_out_folder("--out", out)
    picture = check_out_file("--out", Path(out) / f"run-{slug(environment.name)}.png", streams=False)
    check_out_file("--json", json_path)
    try:
        episode = run_with_progress(environment, gammas, label="Running")
    except KeyboardInterrupt:
        err_console.print("interrupted: the episode was stopped before its end; nothing was written")
        raise typer.Exit(130) from None
    from ..render import plot_map

    say = report_console(json_path)
    failed, written = [], []
    if json_path is not None:
        try:
            write_json(json_path, episode.to_dict())
            written.append(f"record:  {shown(json_path)}")
        except OSError as exc:
            failed.append(write_failed("--json", json_path, exc))
    try:
        plot_map(environment, [episode], picture)
        written.insert(0, f"picture: {shown(picture)}")
    except OSError as exc:
        failed.append(write_failed("picture", picture, exc))
    say.print(summary_table(environment, episode))
    for line in written:
        say.print(line)
    if failed:
        fail("; ".join(failed), code=1)


