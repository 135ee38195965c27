"""``chatmpc replay`` as it goes: each environment's session run over the prompt
file, each trial printed and recorded in the progress file as it ends; then the
pictures, ``report.md`` and the JSON record, or, on Ctrl-C, what was finished."""

from __future__ import annotations

from pathlib import Path

import typer

from .common import err_console, fail, trial_runner, write_failed, write_json


def picture_tag(prompts: Path) -> str:
    """The pictures of a replay are named by its prompt file (replay-paper-map-A.png)."""
    from ..files import slug

    return f"replay-{slug(Path(prompts).stem)}-"


class ReplayRun:
    """The replay as it goes: the steps finished per environment, printed and recorded as they end."""

    def __init__(self, lines, out: Path, json_path, prompts, profile, progress, say, model=None, updater=(None, None)):
        self.lines, self.out, self.json_path, self.model = lines, out, json_path, model
        self.updater, self.update_constant = updater
        self.prompts, self.profile, self.progress, self.say = prompts, profile, progress, say
        self.sessions: list = []
        self.steps: list[list] = []
        self.finished = False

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

        if self.finished:                           # all written and said already
            raise typer.Exit(130)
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

        target = ("pictures in", self.out)                # what a failing write names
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
            target = ("report", self.out / "report.md")
            report = write_atomic(self.out / "report.md",
                                  markdown_report(report_runs, self.out, str(self.prompts), start))
            if self.json_path is not None:
                target = ("--json", self.json_path)
                write_json(self.json_path, {"prompts": str(self.prompts), "complete": True,
                                            "environments": self.records(pictures)})
        except OSError as exc:
            self.progress.close()
            fail(f"{write_failed(*target, exc)}; the trials are kept in {self.progress.path}", code=1)
        self.progress.remove()
        self.finished = True
        for run in pictures.values():
            for drawn in run.values():
                for kind, path in drawn.items():
                    self.say.print(f"{kind:9s} {shown(path, None)}", soft_wrap=True)
        self.say.print(f"report    {shown(report, None)}", soft_wrap=True)
        if self.json_path is not None and str(self.json_path) != "-":
            self.say.print(f"record    {shown(self.json_path, None)}", soft_wrap=True)


def _replay_line(say, step, k: int, total: int, session) -> None:
    from ..outcome import session_lines
    from ..terminal import metres, shown

    environments = session.environments
    trial, e = step.trial, step.trial.episode
    where = "" if trial.environment == next(iter(environments)) else f" (Trial {trial.number} in {shown(trial.environment)})"
    gamma = "  ".join(f"{shown(t)}={g:.4g}" for t, g in trial.gamma.items())
    clear = "  ".join(f"{shown(t)} {metres(c)}" for t, c in e.min_clearance_by_type().items())
    what = step.line.text if step.line is not None else None
    prompt = f"“{shown(what)}”" if what else "(no prompt)"
    same = "  [yellow](θ unchanged)[/]" if step.line is not None and not trial.changed else ""
    note = f"  [yellow]({shown(step.note)})[/]" if step.note else ""
    goal = "" if e.reached_goal else "  [red]goal not reached[/]"
    say.print(
        f"  Trial {k}/{total}{where} {prompt}: γ {gamma}{same}{note} · {e.steps} steps{goal} · "
        f"min clearance {clear} · softened steps {e.softened_steps}",
        soft_wrap=True,
    )
    for line in session_lines(session, trial.outcome):
        say.print(f"    {shown(line, None)}", soft_wrap=True)
