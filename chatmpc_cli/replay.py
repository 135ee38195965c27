"""Replaying a prompt file: Trial 1, then one trial per line, in each environment; the report.

A line of a prompt file is a sentence, or one of the chat's commands that
change theta (``/set TYPE=VALUE``, ``/env NAME|PATH``, ``/undo``, ``/reset``).
Any other line starting with ``/`` is refused when the file is read: a slash
line is never taken for a sentence.  Lines end as ``reading.iter_lines`` says.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Mapping, NamedTuple, Sequence

from .environment import Environment
from .outcome import labels
from .files import NotRegularFile, reason
from .inputs import read_input, split_lines
from .changes import SessionError
from .session import Session, Trial
from .terminal import metres

MAX_PROMPT_FILE_BYTES = 16 << 20
COMMANDS = ("set", "env", "undo", "reset")


class PromptFileError(ValueError):
    """A prompt file that cannot be replayed; the message names the file (and line)."""


class Line(NamedTuple):
    """One line of a prompt file: its number and its text (stripped)."""

    number: int
    text: str

    @property
    def command(self) -> str | None:
        """``set``, ``env``, ``undo`` or ``reset`` for a command line; None for a sentence."""
        if not self.text.startswith("/"):
            return None
        words = self.text[1:].split(None, 1)
        return words[0].lower() if words else ""

    @property
    def argument(self) -> str:
        return self.text[1:].partition(" ")[2].strip() if self.text.startswith("/") else ""


def read_prompt_file(path: Path) -> list[Line]:
    """The lines of a prompt file with their numbers; blank lines and lines starting
    with ``#`` are skipped.  Every line is checked up front."""
    path = Path(path)
    if not os.path.lexists(path):
        raise PromptFileError(f"{path}: no such prompt file")
    if path.is_dir():
        raise PromptFileError(f"{path}: is a folder, not a prompt file")
    try:
        raw = read_input(path, MAX_PROMPT_FILE_BYTES, "a prompt file")
    except NotRegularFile as exc:
        raise PromptFileError(str(exc)) from None
    except OSError as exc:
        raise PromptFileError(f"{path}: cannot be read ({reason(exc)})") from None
    if b"\x00" in raw:
        raise PromptFileError(f"{path}: is a binary file, not text with one prompt per line")
    lines, any_text = [], False
    for number, data in enumerate(split_lines(raw), 1):
        text = _decode(path, number, data)
        any_text = any_text or bool(text.strip())
        stripped = text.strip()
        if stripped and not stripped.startswith("#"):
            lines.append(_checked(path, Line(number, stripped)))
    if not lines:
        what = "has no prompts (only blank lines and # comments)" if any_text else "is empty"
        raise PromptFileError(f"{path}: {what}")
    return lines


def _decode(path: Path, number: int, data: bytes | None) -> str:
    from .interpreter import MAX_PROMPT_CHARS

    if data is None:
        raise PromptFileError(f"{path}: line {number}: the prompt is too long (at most {MAX_PROMPT_CHARS} characters)")
    try:
        return data.decode("utf-8-sig" if number == 1 else "utf-8")
    except UnicodeDecodeError as exc:
        raise PromptFileError(f"{path}: line {number} is not valid UTF-8 text (byte {exc.start + 1})") from None


def _checked(path: Path, line: Line) -> Line:
    from .interpreter import PromptError, check_prompt
    from .theta import gamma_problem, parse_number, split_assignment

    try:
        check_prompt(line.text)
    except PromptError as exc:
        raise PromptFileError(f"{path}: line {line.number}: {exc}") from None
    where = f"{path}: line {line.number}: {line.text[:40]}"
    command, argument = line.command, line.argument
    if command is None:
        return line
    if command not in COMMANDS:
        raise PromptFileError(f"{where}: not a command a prompt file can hold (/set, /env, /undo, /reset); "
                              "a sentence does not start with '/'")
    if command in ("undo", "reset") and argument:
        raise PromptFileError(f"{where}: /{command} takes nothing after it")
    if command == "env" and not argument:
        raise PromptFileError(f"{where}: usage /env NAME or /env PATH")
    if command == "set":
        try:
            value = parse_number(split_assignment(argument)[1])
        except ValueError as exc:
            raise PromptFileError(f"{where}: usage /set TYPE=VALUE ({exc})") from None
        problem = gamma_problem(value)
        if problem:
            raise PromptFileError(f"{where}: gamma {problem}")
    return line


def check_lines(path: Path, lines: Sequence[Line], env: Environment,
                loader: Callable[[str], Environment]) -> None:
    """Check, before anything runs, that every /set names a type of the environment
    it will be in and every /env loads (raises PromptFileError or ConfigError)."""
    from .environment import ConfigError
    from .theta import assignments, checked_gammas

    for line in lines:
        if line.command == "env":
            try:
                env = loader(line.argument)
            except ConfigError as exc:
                raise PromptFileError(f"{path}: line {line.number}: {exc}") from None
        elif line.command == "set":
            try:
                checked_gammas(assignments(line.argument, env.types), env.types, f"environment {env.name}")
            except ValueError as exc:
                raise PromptFileError(f"{path}: line {line.number}: /set: {exc}") from None


def apply_line(session: Session, line: Line) -> str:
    """Carry out one line (a sentence or a command) on the session; return a note
    when it could not change anything (``/undo`` with nothing to undo)."""
    from .theta import assignments

    command = line.command
    if command is None:
        session.prompt(line.text)
    elif command == "set":
        session.set_gammas(assignments(line.argument, session.env.types))
    elif command == "env":
        session.switch(line.argument)
    elif command == "undo":
        try:
            session.undo()
        except SessionError as exc:
            return str(exc)
    elif command == "reset":
        session.reset()
    return ""


@dataclass(frozen=True)
class Step:
    """A trial of a replay and the line that led to it (None for Trial 1)."""

    line: Line | None
    trial: Trial
    gamma_before: dict[str, float] | None
    note: str = ""


def replay_environment(session: Session, lines: Sequence[Line],
                       on_step: Callable[[Step], None] | None = None) -> list[Step]:
    """Trial 1 without a prompt, then a line and a trial per line (``Line`` or
    ``(number, text)``), theta carried from each to the next; the caller sees every
    step as it is done through ``on_step``.  An unsure reading is never applied:
    there is nobody to ask."""
    lines = [line if isinstance(line, Line) else Line(*line) for line in lines]
    steps: list[Step] = []
    trial = session.run_trial()
    steps.append(Step(None, trial, None))
    if on_step is not None:
        on_step(steps[-1])
    for line in lines:
        before = dict(session.theta)
        note = apply_line(session, line)
        trial = session.run_trial()
        steps.append(Step(line, trial, {t: before.get(t, g) for t, g in trial.gamma.items()}, note))
        if on_step is not None:
            on_step(steps[-1])
    return steps


def trial_record(trial: Trial, gamma_before: Mapping[str, float] | None = None, line: Line | None = None,
                 note: str = "") -> dict:
    """One trial of the replay report (JSON)."""
    return {
        "trial": trial.number,
        "environment": trial.environment,
        "line": line.number if line is not None else None,
        "command": line.text if line is not None and line.command else None,
        "prompt": trial.prompt,
        "marker": dict(trial.marker) if trial.marker is not None else None,
        "gamma": dict(trial.gamma),
        "gamma_before": dict(gamma_before) if gamma_before is not None else None,
        "changed": trial.changed,
        "note": note or trial.note or None,
        "outcome": labels(trial.outcome) if trial.prompt is not None else None,
        "episode": trial.episode.to_dict(),
    }


def _cell(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def markdown_report(runs: Sequence[tuple], folder: Path, prompt_file: str, start_note: str) -> str:
    """A short Markdown report: a table per environment and its pictures.  Each run is
    ``(environment, trials, pictures)`` or ``(environment, trials, pictures, lines)``
    where ``lines`` gives each trial's prompt-file line (shown for commands)."""
    lines = ["# ChatMPC replay", "", f"Prompts: `{prompt_file}`. {start_note}", ""]
    for env, trials, pictures, *rest in runs:
        texts = rest[0] if rest else [t.prompt for t in trials]
        lines += [f"## Environment {env.name}", "", f"Source: `{env.source}`", ""]
        head = ["trial", "prompt", "marker", "γ", "steps"]
        head += [f"min clearance {o.type} ({o.position[0]:g}, {o.position[1]:g}) [m]" for o in env.obstacles]
        head += ["softened steps"]
        lines += ["| " + " | ".join(_cell(h) for h in head) + " |", "|" + "---|" * len(head)]
        for t, text in zip(trials, texts):
            marker = ", ".join(f"{k} {v:+d}" if v else f"{k} 0" for k, v in t.marker.items()) if t.marker else "—"
            gamma = ", ".join(f"{k}={g:.4g}" for k, g in t.gamma.items())
            if text is not None and not t.changed:
                gamma += " (unchanged)"
            reached = "" if t.episode.reached_goal else " (goal not reached)"
            row = [str(t.number), text or "—", marker, gamma, f"{t.episode.steps}{reached}"]
            row += [metres(c) for c in t.episode.min_clearance]
            row += [str(t.episode.softened_steps)]
            lines.append("| " + " | ".join(_cell(c) for c in row) + " |")
        lines.append("")
        for kind, path in pictures.items():
            rel = os.path.relpath(path, folder)
            lines.append(f"![{kind} {env.name}]({Path(rel).as_posix()})")
        lines.append("")
    return "\n".join(lines).rstrip("\n") + "\n"
