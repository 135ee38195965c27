"""``chatmpc replay``: the personalization loop from a prompt file, in each environment."""

from __future__ import annotations

from pathlib import Path
from typing import List, Optional

import typer

from .common import DEFAULT_OUT, ENV_HELP, ENV_METAVAR, MODEL_HELP, UPDATE_CONSTANT_HELP, UPDATE_HELP, check_out_file, \
    check_out_folder, check_updater, err_console, fail, load_env, report_console, trial_runner, write_failed, \
    write_json


def replay(
    prompts: Path = typer.Argument(..., metavar="PROMPT_FILE",
                                   help="Text file with one prompt per line (blank lines and # comments skipped; "
                                   "/set, /env, /undo and /reset lines are commands)."),
    env: Optional[List[str]] = typer.Option(None, "--env", "-e", metavar=ENV_METAVAR,
                                            help=ENV_HELP + " Repeatable; default A."),
    profile: Optional[Path] = typer.Option(None, "--profile", "-p", metavar="FILE",
                                           help="Start from this profile's θ (read only)."),
    out: Path = typer.Option(DEFAULT_OUT, "--out", "-o", metavar="DIR", help="Folder for the pictures and report.md."),
    json_path: Optional[Path] = typer.Option(
        None, "--json", metavar="PATH", help="Also write every trial as JSON here ('-': standard output, the rest "
        "then goes to standard error)."),
    model: Optional[str] = typer.Option(None, "--model", "-m", metavar="NAME|DIR", help=MODEL_HELP),
    resume: bool = typer.Option(False, "--resume", help="Carry on an interrupted replay of the same prompts from "
                                "its last finished trial (kept in OUT/replay-progress.jsonl)."),
    update: Optional[str] = typer.Option(None, "--update", metavar="RULE", help=UPDATE_HELP),
    update_constant: Optional[float] = typer.Option(None, "--update-constant", metavar="D", help=UPDATE_CONSTANT_HELP),
) -> None:
    """Replay a prompt file: Trial 1 without a prompt, then one trial per line, in each environment.

    θ is carried from line to line within an environment and starts afresh (at
    gamma0, or at --profile's θ) in each.  Everything is checked before the first
    trial runs; each trial is recorded as it ends, so an interrupted replay keeps
    what it finished and --resume carries on.
    """
    from ..environment_file import load_environment
    from ..progress import PROGRESS_NAME, fingerprint

    updater = check_updater(update, update_constant)
    lines = _read_lines(prompts)
    environments = _environments(env or ["A"])
    visited = _check_lines(prompts, lines, environments)
    theta0 = _start_theta(profile, environments)
    out = check_out_folder("--out", out)
    for path in [out / "report.md", out / PROGRESS_NAME] + _picture_files(out, visited, picture_tag(prompts)):
        check_out_file("--out", path, streams=False)
    check_out_file("--json", json_path)
    if not resume and (out / PROGRESS_NAME).exists():
        fail(f"{out / PROGRESS_NAME} holds the finished trials of an interrupted replay: add --resume to carry "
             "on, or remove the file to start afresh")
    header = {**fingerprint(Path(prompts).resolve(), [e.source for e in environments], theta0, model),
              "updater": updater.name, "update_constant": update_constant}
    needs_model = any(line.command is None for line in lines)        # commands alone need no sentence model
    interpreter = _interpreter(environments[0].types, model) if needs_model else None
    out.mkdir(parents=True, exist_ok=True)
    progress = _progress(out / PROGRESS_NAME, header, resume, report_console(json_path))
    run = _Run(lines, out, json_path, prompts, profile, progress, report_console(json_path), model,
               (updater.name, update_constant))
    try:
        for i, e in enumerate(environments):
            run.environment(i, e, interpreter, theta0, load_environment)
    except KeyboardInterrupt:
        run.interrupted()
    run.finish()


def _read_lines(prompts: Path):
    from ..replay import PromptFileError, read_prompt_file

    try:
        return read_prompt_file(prompts)
    except PromptFileError as exc:
        fail(str(exc))


def _environments(names: List[str]):
    import dataclasses

    environments, seen = [], {}
    for name in names:
        e = load_env(name)
        seen[e.name] = seen.get(e.name, 0) + 1
        if seen[e.name] > 1:
            e = dataclasses.replace(e, name=f"{e.name}-{seen[e.name]}")
        environments.append(e)
    return environments


def _check_lines(prompts: Path, lines, environments):
    """Every /set and /env line, in every environment, before anything runs; the environments visited."""
    from ..environment import ConfigError
    from ..environment_file import load_environment
    from ..replay import PromptFileError, check_lines

    visited = {e.name: e for e in environments}
    loaded = {}

    def loader(name):
        if name not in loaded:
            loaded[name] = load_environment(name)
            visited.setdefault(loaded[name].name, loaded[name])
        return loaded[name]

    for e in environments:
        try:
            check_lines(prompts, lines, e, loader)
        except (PromptFileError, ConfigError) as exc:
            fail(str(exc))
    return list(visited.values())


def _start_theta(profile: Optional[Path], environments):
    from ..profile import ProfileError, read_profile

    if profile is None:
        return None
    try:
        theta0 = read_profile(profile).theta
    except ProfileError as exc:
        fail(str(exc))
    for e in environments:
        if not any(t in theta0 for t in e.types):
            fail(f"profile {profile} is for obstacle types {', '.join(theta0)}; "
                 f"environment {e.name} has {', '.join(e.types)}")
    return theta0


def picture_tag(prompts: Path) -> str:
    """The pictures of a replay are named by its prompt file (replay-paper-map-A.png)."""
    from ..files import slug

    return f"replay-{slug(Path(prompts).stem)}-"


def _picture_files(out: Path, environments, tag: str) -> list[Path]:
    from ..pictures import picture_paths

    return [p for e in environments for p in picture_paths(out, e, tag).values()]


def _progress(path: Path, header: dict, resume: bool, say):
    from ..progress import Progress, ResumeError
    from ..terminal import shown

    try:
        if resume and path.exists():
            progress = Progress.resume(path, header)
            say.print(f"resuming: {len(progress.done)} finished trials in {shown(path)}", soft_wrap=True)
            return progress
        if resume:
            say.print(f"nothing to resume ({shown(path)} is not there): replaying from the start", soft_wrap=True)
        return Progress.start(path, header)
    except ResumeError as exc:
        fail(str(exc))
    except OSError as exc:
        fail(write_failed("progress file", path, exc))


def _interpreter(types, model):
    from ..interpreter import Interpreter, ModelError

    interpreter = Interpreter(types, model=model)
    try:
        with err_console.status("loading the sentence model ..."):
            interpreter.load()
    except ModelError as exc:
        fail(str(exc))
    return interpreter


class _Run:
    """The replay as it goes: the steps finished per environment, printed and recorded as they end."""

    def __init__(self, lines, out: Path, json_path, prompts, profile, progress, say, model=None, updater=(None, None)):
        self.lines, self.out, self.json_path, self.model = lines, out, json_path, model
        self.updater, self.update_constant = updater
        self.prompts, self.profile, self.progress, self.say = prompts, profile, progress, say
        self.sessions: list = []
        self.steps: list[list] = []

    @property
    def total(self) -> int:
        return len(self.lines) + 1

    def environment(self, i: int, e, interpreter, theta0, loader) -> None:
        from ..progress import Restorer, ResumeError
        from ..replay import replay_environment
        from ..session import Session
        from ..terminal import shown

        restorer = Restorer([d for d in self.progress.done if d["run"] == i], trial_runner)
        session = Session(e, out=self.out, model=self.model, interpreter=interpreter, theta=theta0,
                          runner=restorer, draw=False, loader=loader, picture_tag=picture_tag(self.prompts),
                          updater=self.updater, update_constant=self.update_constant)
        self.sessions.append(session)
        self.steps.append([])
        self.say.print(f"[bold]Environment {shown(e.name)}[/]  ({shown(e.source)})", soft_wrap=True)
        for note in session.notes:
            self.say.print(f"  [yellow]note:[/] {shown(note, None)}", soft_wrap=True)
        try:
            replay_environment(session, self.lines, on_step=lambda step: self.step(i, step, restorer.restored))
        except ResumeError as exc:
            self.progress.close()
            fail(str(exc))

    def step(self, i: int, step, restored: bool) -> None:
        from ..replay import trial_record

        if not restored:
            record = trial_record(step.trial, step.gamma_before, step.line, step.note)
            try:
                self.progress.add(i, record, step.trial.episode.violation)
            except OSError as exc:
                self.say.print(f"[yellow]note:[/] {write_failed('progress file', self.progress.path, exc)}")
        self.steps[i].append(step)                  # counted once it is kept
        if not restored:
            _replay_line(self.say, step, len(self.steps[i]), self.total, self.sessions[i])

    def records(self, pictures=None) -> list[dict]:
        from ..replay import trial_record

        out = []
        for k, (session, steps) in enumerate(zip(self.sessions, self.steps)):
            e = session.environments[next(iter(session.environments))]
            drawn = (pictures or {}).get(k, {})
            out.append({"environment": e.name, "source": e.source, "pictures": drawn.get(e.name, {}),
                        **({"other_pictures": {n: p for n, p in drawn.items() if n != e.name}} if len(drawn) > 1
                           else {}),
                        "trials": [trial_record(s.trial, s.gamma_before, s.line, s.note) for s in steps]})
        return out

    def interrupted(self) -> None:
        from ..terminal import shown

        self.progress.close()
        try:                                        # what the progress file keeps, restored trials included
            done = self.progress.path.read_text(encoding="utf-8").count("\n") - 1
        except OSError:
            done = sum(len(s) for s in self.steps)
        if self.json_path is not None:
            try:
                write_json(self.json_path, {"prompts": str(self.prompts), "complete": False,
                                            "environments": self.records()})
            except OSError as exc:
                self.say.print(f"[yellow]note:[/] {write_failed('--json', self.json_path, exc)}")
        err_console.print(f"interrupted after {done} finished trials; they are kept in {shown(self.progress.path)}"
                          f"{' and ' + shown(self.json_path) if self.json_path is not None else ''}; the same "
                          "command with --resume carries on", soft_wrap=True)
        raise typer.Exit(130)

    def finish(self) -> None:
        from ..files import write_atomic
        from ..replay import markdown_report
        from ..terminal import shown

        try:
            pictures, report_runs = {}, []
            for k, (session, steps) in enumerate(zip(self.sessions, self.steps)):
                pictures[k] = {}
                for key, env in session.environments.items():
                    trials = session.trials[key]
                    if trials:
                        pictures[k][key] = session.draw_pictures(key)
                        ids = {id(t) for t in trials}
                        texts = [s.line.text if s.line else None for s in steps if id(s.trial) in ids]
                        report_runs.append((env, trials, pictures[k][key], texts))
            start = (f"θ started at profile `{self.profile}`." if self.profile is not None
                     else "θ started at each environment's gamma0.")
            report = write_atomic(self.out / "report.md",
                                  markdown_report(report_runs, self.out, str(self.prompts), start))
            if self.json_path is not None:
                write_json(self.json_path, {"prompts": str(self.prompts), "complete": True,
                                            "environments": self.records(pictures)})
        except OSError as exc:
            self.progress.close()
            fail(f"cannot write the results ({exc}); the trials are kept in {self.progress.path}", code=1)
        self.progress.remove()
        for run in pictures.values():
            for drawn in run.values():
                for kind, path in drawn.items():
                    self.say.print(f"{kind:9s} {shown(path, None)}", soft_wrap=True)
        self.say.print(f"report    {shown(report, None)}", soft_wrap=True)
        if self.json_path is not None and str(self.json_path) != "-":
            self.say.print(f"record    {shown(self.json_path, None)}", soft_wrap=True)


def _replay_line(say, step, k: int, total: int, session) -> None:
    from ..outcome import session_lines
    from ..terminal import shown

    environments = session.environments
    trial, e = step.trial, step.trial.episode
    where = "" if trial.environment == next(iter(environments)) else f" (Trial {trial.number} in {shown(trial.environment)})"
    gamma = "  ".join(f"{shown(t)}={g:.4g}" for t, g in trial.gamma.items())
    clear = "  ".join(f"{shown(t)} {c:.3f}" for t, c in e.min_clearance_by_type().items())
    what = step.line.text if step.line is not None else None
    prompt = f"“{shown(what)}”" if what else "(no prompt)"
    same = "  [yellow](θ unchanged)[/]" if step.line is not None and not trial.changed else ""
    note = f"  [yellow]({shown(step.note)})[/]" if step.note else ""
    goal = "" if e.reached_goal else "  [red]goal not reached[/]"
    say.print(
        f"  Trial {k}/{total}{where} {prompt}: γ {gamma}{same}{note} · {e.steps} steps{goal} · "
        f"min clearance {clear} · violations {e.barrier_violations}",
        soft_wrap=True,
    )
    for line in session_lines(session, trial.outcome):
        say.print(f"    {shown(line, None)}", soft_wrap=True)
