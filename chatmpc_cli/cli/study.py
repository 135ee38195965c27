"""``chatmpc study``: simulated users through the personalization loop, per updater."""

from __future__ import annotations

import time
from pathlib import Path
from typing import List, Optional

import typer

from ..terminal import shown
from .common import ENV_METAVAR, DEFAULT_OUT, MODEL_HELP, UPDATE_CONSTANT_HELP, err_console, fail, load_env, report_console, \
    to_stdout, write_failed, check_out_file, check_out_folder


def study(
    env: Optional[List[str]] = typer.Option(None, "--env", "-e", metavar=ENV_METAVAR, help="Environment (A, B or a YAML file); repeatable. "
                                            "Default A unless --random is given."),
    random: int = typer.Option(0, "--random", metavar="N", help="Also this many seeded random environments."),
    users: int = typer.Option(20, "--users", "-n", metavar="N", help="Simulated users; user i lives in environment i mod E."),
    update: Optional[List[str]] = typer.Option(None, "--update", metavar="NAME", help="Updater to compare (paper, additive, "
                                               "adaptive); repeatable. Default: paper and adaptive."),
    update_constant: Optional[float] = typer.Option(None, "--update-constant", metavar="D", help=UPDATE_CONSTANT_HELP),
    budget: int = typer.Option(8, "--budget", metavar="N", help="Prompts a user types at most before giving up."),
    seed: int = typer.Option(0, "--seed", metavar="N", help="The same seed gives the same study, however many workers run it."),
    out: Path = typer.Option(DEFAULT_OUT / "study", "--out", "-o", metavar="DIR", help="Folder for the users, report and plots."),
    json_path: Optional[Path] = typer.Option(None, "--json", metavar="PATH", help="Also write the summary and every user as JSON "
                                              "('-': standard output, the rest to standard error)."),
    oracle: bool = typer.Option(False, "--oracle", help="Read each sentence as its true marker (no interpreter)."),
    workers: Optional[int] = typer.Option(None, "--workers", "-w", metavar="N", help="Start a local Dask cluster of N processes."),
    scheduler: Optional[str] = typer.Option(None, "--scheduler", metavar="tcp://HOST:PORT", help="Run on the Dask cluster at tcp://HOST:PORT."),
    resume: bool = typer.Option(False, "--resume", help="Continue the study in --out, running only missing users."),
    model: Optional[str] = typer.Option(None, "--model", "-m", metavar="NAME|FOLDER", help=MODEL_HELP),
) -> None:
    """Run simulated users through the loop with each updater; write a report, plots and JSON.

    Each user has a hidden preferred clearance band per obstacle type; after each
    trial it says one sentence (from prompts/users/) about the type furthest out
    of its band, until satisfied or out of budget.  Finished users are kept in
    OUT/users.jsonl as they arrive: after Ctrl-C or a crash, --resume continues.
    """
    from ..study import StudySettings

    updaters = _check(users, random, budget, workers, scheduler, update, update_constant, json_path, env)
    named = [load_env(e) for e in (env or ([] if random else ["A"]))]
    if len({e.name for e in named}) != len(named):
        fail("--env: two environments have the same name")
    settings = StudySettings(tuple(e.name for e in named), random, users, updaters, budget, seed, oracle,
                             update_constant, model)
    _run(settings, named, check_out_folder("--out", Path(out)), json_path, workers, scheduler, resume)


def _check(users, random, budget, workers, scheduler, update, update_constant, json_path, env) -> tuple:
    from .common import check_updater

    if users < 1:
        fail(f"--users {users}: must be at least 1")
    if random < 0:
        fail(f"--random {random}: must be 0 or more")
    if not 1 <= budget <= 100:
        fail(f"--budget {budget}: must be between 1 and 100 prompts")
    if workers is not None and workers < 1:
        fail(f"--workers {workers}: must be at least 1")
    if workers is not None and scheduler is not None:
        fail("--workers and --scheduler: give one or the other")
    if scheduler is not None and not scheduler.startswith(("tcp://", "tls://")):
        fail(f"--scheduler {scheduler!r}: expected an address such as tcp://127.0.0.1:8786")
    check_out_file("--json", json_path)
    names = [check_updater(u, update_constant).name for u in (update or ["paper", "adaptive"])]
    if len(set(names)) != len(names):
        fail(f"--update: {', '.join(names)} names an updater twice")
    if len(set(env or [])) != len(env or []):
        fail("--env: the same environment is given twice")
    return tuple(names)


def _run(settings, named, out: Path, json_path, workers, scheduler, resume) -> None:
    from ..study_dask import StudyError, StudyStore

    store = StudyStore(out)
    try:
        done = store.open(settings.to_dict(), resume)
    except StudyError as exc:
        fail(str(exc))
    except OSError as exc:
        fail(f"--out {out}: cannot be written ({exc.strerror or exc})")
    environments = _environments(settings, named, out)
    todo = [i for i in range(settings.users) if i not in done]
    say = report_console(json_path)       # standard error when the record goes to standard output
    if resume:
        say.print(f"resuming {shown(out, None)}: {len(done)} of {settings.users} users already done", soft_wrap=True)
    if todo and not workers and not scheduler and not settings.oracle:
        _load_model(settings.model)
    started = time.perf_counter()
    ran, failed, first = _execute(settings, environments, todo, store, len(done), workers, scheduler)
    seconds = time.perf_counter() - started
    episodes = sum(r["episodes"] for r in ran)
    store.log_run({"workers": workers, "scheduler": scheduler, "users": len(ran), "failed": len(failed),
                   "episodes": episodes, "seconds": round(seconds, 3),
                   "first_user_seconds": None if first is None else round(first - started, 3),
                   "first_user_episodes": ran[0]["episodes"] if ran else 0})
    if ran:
        say.print(f"{len(ran)} users, {episodes} episodes in {seconds:.1f} s "
                      f"({episodes / max(seconds, 1e-9):.1f} episodes/s)")
    if failed:
        for index, exc in failed[:10]:
            err_console.print(f"[bold red]error:[/] user {index}: {type(exc).__name__}: {exc}", soft_wrap=True,
                              markup=True)
        fail(f"{len(failed)} users failed; the others are kept in {store.users_path} (--resume retries)", 1)
    _finish(settings, environments, store, out, json_path)


def _load_model(model) -> None:
    from ..interpreter import ModelError
    from ..study_dask import shared_interpreter

    try:
        with err_console.status("loading the sentence model ..."):
            shared_interpreter(model, False)
    except ModelError as exc:
        fail(str(exc))


def _environments(settings, named, out: Path):
    from rich.progress import Progress

    from ..files import write_atomic
    from ..parts import Parts
    from ..study import Episodes
    from ..study_envs import environment_yaml, study_environments

    with Progress(console=err_console, transient=True, disable=not err_console.is_terminal) as progress:
        task = progress.add_task("random environments", total=settings.random)
        environments = study_environments(named, settings.random, settings.seed, Episodes(Parts()),
                                          lambda k, n: progress.update(task, completed=k))
    try:
        for e in environments[len(named):]:
            write_atomic(out / "environments" / f"{e.name}.yaml", environment_yaml(e), durable=False)
    except OSError as exc:
        fail(f"--out {out}: cannot be written ({exc.strerror or exc})")
    return environments


def _execute(settings, environments, todo, store, already, workers, scheduler):
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, \
        TimeRemainingColumn

    from ..study_dask import StudyError, execute

    ran, failed, first = [], [], []
    columns = (TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(), TextColumn("users"),
               TimeElapsedColumn(), TextColumn("left"), TimeRemainingColumn())
    with Progress(*columns, console=err_console, transient=True, disable=not err_console.is_terminal) as progress:
        task = progress.add_task("study", total=settings.users, completed=already)

        def done(record):
            store.append(record)
            ran.append(record)
            first.append(time.perf_counter())
            progress.advance(task)

        try:
            execute(settings, environments, todo, done, lambda i, exc: failed.append((i, exc)), workers, scheduler,
                    on_started=lambda where: progress.update(task, description=f"study {where}"))
        except KeyboardInterrupt:
            progress.stop()
            kept = already + len(ran)
            err_console.print(f"interrupted: {kept} of {settings.users} users kept in {store.users_path}; "
                              f"--resume continues", soft_wrap=True, markup=False)
            raise typer.Exit(130)
        except StudyError as exc:
            progress.stop()
            fail(str(exc))
    return ran, failed, first[0] if first else None


def _finish(settings, environments, store, out: Path, json_path) -> None:
    from ..files import write_atomic
    from ..study import summarize
    from ..study_report import print_summary, study_record, write_report
    from .common import write_json

    records = [r for _, r in sorted(store.finished().items()) if r["index"] < settings.users]
    summary = summarize(records, settings.updaters, [e.name for e in environments])
    record = study_record(settings, summary, records)
    target = ("summary", out / "summary.json")                # what a failing write names
    try:
        write_atomic(out / "summary.json", _dumps({k: v for k, v in record.items() if k != "users"}))
        target = ("report in", out)
        pictures = write_report(settings, environments, summary, records, out)
        if json_path is not None:
            target = ("--json", Path(json_path))
            write_json(Path(json_path), record)
    except OSError as exc:
        fail(f"{write_failed(*target, exc)}; the users are kept in {out}", code=1)
    say = report_console(json_path)
    print_summary(say, summary, settings)
    for kind, path in pictures.items():
        say.print(f"{kind:10s} {shown(path, None)}", soft_wrap=True)
    if json_path is not None and not to_stdout(json_path):
        say.print(f"record     {shown(json_path, None)}", soft_wrap=True)


def _dumps(payload) -> str:
    import json

    return json.dumps(payload, indent=1) + "\n"
