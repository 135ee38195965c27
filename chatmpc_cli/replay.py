"""Replaying a prompt file: Trial 1, then one trial per prompt, in each environment; the report."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Callable, Mapping, Sequence

from .environment import Environment
from .outcome import labels
from .session import Session, Trial


class PromptFileError(ValueError):
    """A prompt file that cannot be replayed; the message names the file (and line)."""


def read_prompt_file(path: Path) -> list[tuple[int, str]]:
    """The prompts of a file, one per line, with their line numbers; blank lines and
    lines starting with ``#`` are skipped.  Every prompt is checked up front."""
    from .interpreter import PromptError, check_prompt

    path = Path(path)
    if not path.exists():
        raise PromptFileError(f"{path}: no such prompt file")
    if path.is_dir():
        raise PromptFileError(f"{path}: is a folder, not a prompt file")
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise PromptFileError(f"{path}: cannot be read ({exc.strerror or exc})") from None
    if b"\x00" in raw:
        raise PromptFileError(f"{path}: is a binary file, not text with one prompt per line")
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise PromptFileError(f"{path}: line {line} is not valid UTF-8 text (byte {exc.start + 1})") from None
    prompts = []
    for number, line in enumerate(text.splitlines(), 1):
        stripped = line.strip()
        if not stripped or stripped.startswith("#"):
            continue
        try:
            prompts.append((number, check_prompt(stripped)))
        except PromptError as exc:
            raise PromptFileError(f"{path}: line {number}: {exc}") from None
    if not prompts:
        what = "is empty" if not text.strip() else "has no prompts (only blank lines and # comments)"
        raise PromptFileError(f"{path}: {what}")
    return prompts


def trial_record(trial: Trial, gamma_before: Mapping[str, float] | None = None) -> dict:
    """One trial of the replay report (JSON)."""
    return {
        "trial": trial.number,
        "prompt": trial.prompt,
        "marker": dict(trial.marker) if trial.marker is not None else None,
        "gamma": dict(trial.gamma),
        "gamma_before": dict(gamma_before) if gamma_before is not None else None,
        "changed": trial.changed,
        "note": trial.note or None,
        "outcome": labels(trial.outcome) if trial.prompt is not None else None,
        "episode": trial.episode.to_dict(),
    }


def _cell(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def markdown_report(runs: Sequence[tuple[Environment, Sequence[Trial], Mapping[str, str]]], folder: Path,
                    prompt_file: str, start_note: str) -> str:
    """A short Markdown report: a table per environment and its pictures."""
    lines = ["# ChatMPC replay", "", f"Prompts: `{prompt_file}`. {start_note}", ""]
    for env, trials, pictures in runs:
        lines += [f"## Environment {env.name}", "", f"Source: `{env.source}`", ""]
        head = ["trial", "prompt", "marker", "γ", "steps"]
        head += [f"min clearance {o.type} ({o.position[0]:g}, {o.position[1]:g}) [m]" for o in env.obstacles]
        head += ["violations"]
        lines += ["| " + " | ".join(_cell(h) for h in head) + " |", "|" + "---|" * len(head)]
        for t in trials:
            marker = ", ".join(f"{k} {v:+d}" if v else f"{k} 0" for k, v in t.marker.items()) if t.marker else "—"
            gamma = ", ".join(f"{k}={g:.4g}" for k, g in t.gamma.items())
            if t.prompt is not None and not t.changed:
                gamma += " (unchanged)"
            reached = "" if t.episode.reached_goal else " (goal not reached)"
            row = [str(t.number), t.prompt or "—", marker, gamma, f"{t.episode.steps}{reached}"]
            row += [f"{c:.3f}" for c in t.episode.min_clearance]
            row += [str(t.episode.barrier_violations)]
            lines.append("| " + " | ".join(_cell(c) for c in row) + " |")
        lines.append("")
        for kind, path in pictures.items():
            rel = os.path.relpath(path, folder)
            lines.append(f"![{kind} {env.name}]({Path(rel).as_posix()})")
        lines.append("")
    return "\n".join(lines).rstrip("\n") + "\n"


def replay_environment(session: Session, prompts: Sequence[tuple[int, str]],
                       on_trial: Callable[[Trial], None] | None = None) -> list[dict | None]:
    """Trial 1 without a prompt, then a prompt and a trial per line of ``prompts``, theta
    carried from each to the next.  Returns theta (of the environment's types) before
    each trial, None for Trial 1."""
    befores: list[dict | None] = [None]
    trial = session.run_trial()
    if on_trial is not None:
        on_trial(trial)
    for _, prompt in prompts:
        change = session.prompt(prompt)
        befores.append({t: change.gamma_before[t] for t in session.env.types})
        trial = session.run_trial()
        if on_trial is not None:
            on_trial(trial)
    return befores
