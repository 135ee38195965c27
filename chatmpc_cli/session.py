"""The personalization loop: prompt -> interpreter -> theta -> next trial -> pictures.

A :class:`Session` holds the current environment, the parameter theta (one
barrier rate gamma per obstacle type), the trials run so far in each
environment, and the history of every change of theta.  With a profile path
the history and theta are kept in a JSON profile, rewritten atomically after
every change, so a later session can resume where this one stopped.

Nothing here prints: every method returns what happened, and the terminal
front end (``chat.py``) or the batch command (``replay``) shows it.
"""

from __future__ import annotations

import json
import math
import os
import time
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import TYPE_CHECKING, Callable, Mapping, Sequence

from .environment import Environment, load_environment
from .files import write_atomic

if TYPE_CHECKING:  # the control loop (cvxpy) is imported only when a trial runs
    from .episode import Episode

PROFILE_FORMAT = 1
GAMMA_MIN = 0.01

# Runs one episode: (environment, gamma, controller, label) -> Episode.
Runner = Callable[[Environment, Mapping[str, float], object, str], "Episode"]


class SessionError(ValueError):
    """A request the session cannot carry out; the message says why, in one line."""


class ProfileError(ValueError):
    """A profile that cannot be used as it is.

    ``action`` says what the caller should do: ``"backup"`` (the file is
    unreadable: move it aside and start fresh) or ``"refuse"`` (the file is
    fine but not for this program version or environment: leave it alone).
    """

    def __init__(self, message: str, action: str):
        super().__init__(message)
        self.action = action


@dataclass(frozen=True)
class Trial:
    """One run from start to goal in the personalization loop."""

    number: int                      # 1, 2, ... within its environment
    environment: str
    gamma: dict[str, float]          # theta restricted to the environment's types
    prompt: str | None
    marker: dict[str, int] | None
    episode: "Episode"
    pictures: dict[str, str] = field(default_factory=dict)
    changed: bool = True             # did theta change since the previous trial here
    note: str = ""
    seconds: dict[str, float] = field(default_factory=dict)   # episode, pictures

    @property
    def label(self) -> str:
        from .render import trial_label

        return trial_label(self.number, self.episode, self.prompt)

    def summary(self, env: Environment) -> dict:
        """What the profile keeps of a trial (the episode itself is not stored)."""
        e = self.episode
        return {
            "trial": self.number,
            "environment": self.environment,
            "gamma": dict(self.gamma),
            "steps": e.steps,
            "reached_goal": bool(e.reached_goal),
            "min_clearance": [
                {"type": o.type, "position": list(o.position), "clearance": round(float(c), 6)}
                for o, c in zip(env.obstacles, e.min_clearance)
            ],
            "min_clearance_by_type": {t: round(c, 6) for t, c in e.min_clearance_by_type().items()},
            "barrier_violations": e.barrier_violations,
            "pictures": dict(self.pictures),
        }


@dataclass(frozen=True)
class Change:
    """What one command did to theta."""

    kind: str                        # prompt, set, undo, reset, env
    gamma_before: dict[str, float]
    gamma_after: dict[str, float]
    marker: dict[str, int] | None = None
    note: str = ""
    notes: tuple[str, ...] = ()      # extra remarks (types added, kept, ...)
    entry: int | None = None         # index in the history

    @property
    def changed(self) -> bool:
        return any(
            not math.isclose(self.gamma_before.get(t, math.nan), g, rel_tol=1e-12)
            for t, g in self.gamma_after.items()
        ) or set(self.gamma_before) != set(self.gamma_after)


def now() -> str:
    return datetime.now(timezone.utc).astimezone().isoformat(timespec="seconds")


def slug(name: str) -> str:
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in name) or "env"


# -------------------------------------------------------------------- profile


def read_profile(path: Path) -> dict:
    """Read and check a profile; raise ProfileError with a one-line reason."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except IsADirectoryError:
        raise ProfileError(f"profile {path} is a folder, not a file", "refuse") from None
    except OSError as exc:
        raise ProfileError(f"profile {path} cannot be read ({exc.strerror or exc})", "refuse") from None
    try:
        data = json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        where = f" at line {exc.lineno}, column {exc.colno}" if isinstance(exc, json.JSONDecodeError) else ""
        raise ProfileError(f"profile {path} is not valid JSON{where}", "backup") from None
    if not isinstance(data, dict):
        raise ProfileError(f"profile {path} is not a ChatMPC profile (not a JSON object)", "backup")
    version = data.get("format")
    if version != PROFILE_FORMAT:
        if isinstance(version, int) and not isinstance(version, bool):
            raise ProfileError(
                f"profile {path} has format version {version}; this ChatMPC reads version {PROFILE_FORMAT}",
                "refuse",
            )
        raise ProfileError(f"profile {path} is not a ChatMPC profile (no valid 'format' field)", "backup")
    theta = data.get("theta")
    gamma0 = data.get("gamma0", theta)
    history = data.get("history", [])
    for name, value in (("theta", theta), ("gamma0", gamma0)):
        if not isinstance(value, dict) or not value:
            raise ProfileError(f"profile {path}: field '{name}' must be a mapping of type to gamma", "backup")
        for t, g in value.items():
            if isinstance(g, bool) or not isinstance(g, (int, float)) or not (0 < g <= 1):
                raise ProfileError(
                    f"profile {path}: field '{name}.{t}' must be a number in (0, 1]; got {g!r}", "backup"
                )
    if not isinstance(history, list) or not all(isinstance(h, dict) for h in history):
        raise ProfileError(f"profile {path}: field 'history' must be a list of entries", "backup")
    return {
        "format": PROFILE_FORMAT,
        "created": data.get("created") or now(),
        "theta": {str(t): float(g) for t, g in theta.items()},
        "gamma0": {str(t): float(g) for t, g in gamma0.items()},
        "history": history,
    }


def backup_profile(path: Path) -> Path:
    """Move a profile aside as ``<name>.bak-<timestamp>``; return the new path."""
    path = Path(path)
    stamp = datetime.now().strftime("%Y%m%d-%H%M%S")
    target = path.with_name(f"{path.name}.bak-{stamp}")
    n = 1
    while target.exists():
        n += 1
        target = path.with_name(f"{path.name}.bak-{stamp}-{n}")
    os.replace(path, target)
    return target


# -------------------------------------------------------------------- pictures


def _worker_init() -> None:
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)   # Ctrl-C is for the chat, not for drawing
    from . import render

    render._pyplot()


def _worker_ready() -> bool:
    return True


def _usable_cpus() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


class PictureWorker:
    """A second process that draws the map while this one draws the clearance plot.

    Drawing dominates a chat turn and the two pictures are independent, so on a
    machine with a spare core a turn's pictures take about as long as the slower
    of the two.  The process starts in the background; until it is ready, or if
    it ever fails, the pictures are simply drawn here one after the other.
    """

    def __init__(self):
        self._pool = None
        self._ready = None
        try:
            import multiprocessing
            from concurrent.futures import ProcessPoolExecutor

            context = multiprocessing.get_context("spawn")
            self._pool = ProcessPoolExecutor(1, mp_context=context, initializer=_worker_init)
            self._ready = self._pool.submit(_worker_ready)
        except Exception:  # no processes available here: draw in this process
            self._pool = None

    @property
    def ready(self) -> bool:
        return self._pool is not None and self._ready is not None and self._ready.done() \
            and self._ready.exception() is None

    def submit(self, fn, *args):
        """The future of fn(*args) in the worker, or None to draw here instead."""
        if not self.ready:
            return None
        try:
            return self._pool.submit(fn, *args)
        except Exception:
            self.close()
            return None

    def close(self) -> None:
        pool, self._pool = self._pool, None
        if pool is not None:
            pool.shutdown(wait=False, cancel_futures=True)


# -------------------------------------------------------------------- session


class Session:
    """The personalization loop over one or more environments.

    ``theta`` holds a gamma for every obstacle type seen in this session (or
    its profile); each environment uses the gammas of its own types.  One
    Controller is built per environment and one Interpreter is shared.
    """

    def __init__(
        self,
        env: Environment,
        out: Path | None = None,
        profile: Path | None = None,
        model: str | None = None,
        interpreter=None,
        theta: Mapping[str, float] | None = None,
        runner: Runner | None = None,
        loader: Callable[[str], Environment] = load_environment,
        draw: bool = True,
        parallel_pictures: bool = False,
    ):
        self.out = Path(out) if out is not None else None
        self.profile_path = Path(profile) if profile is not None else None
        self.model = model
        self.runner = runner
        self.loader = loader
        self.draw = draw
        self._worker: PictureWorker | None = None
        self.env = env
        self.environments: dict[str, Environment] = {}
        self.trials: dict[str, list[Trial]] = {}
        self.history: list[dict] = []
        self.created = now()
        self.notes: list[str] = []      # remarks from opening (profile resumed, types added)
        self._controllers: dict[str, object] = {}
        self._interpreters: dict[tuple[str, ...], object] = {}
        self._base_interpreter = interpreter
        self._pending: int | None = None   # history entry waiting for its trial
        self._key = self._register(env)

        self.gamma0: dict[str, float] = {}
        self.theta: dict[str, float] = {}
        if theta is not None:
            self.theta = {t: float(g) for t, g in theta.items()}
            self.gamma0 = dict(self.theta)
        if self.profile_path is not None and self.profile_path.exists():
            self._resume(read_profile(self.profile_path))
        added = self._adopt_types(env)
        if added:
            self.notes.append(added)
        if parallel_pictures and _usable_cpus() >= 2:
            self._worker = PictureWorker()

    # ---------------------------------------------------------------- opening

    def _resume(self, data: dict) -> None:
        theta = data["theta"]
        shared = [t for t in self.env.types if t in theta]
        if not shared:
            raise ProfileError(
                f"profile {self.profile_path} is for obstacle types {', '.join(theta)}; environment "
                f"{self.env.name} has {', '.join(self.env.types)} (choose another --profile or --env)",
                "refuse",
            )
        self.theta = dict(theta)
        self.gamma0 = {**theta, **data["gamma0"]}
        self.history = list(data["history"])
        self.created = data["created"]
        shown = ", ".join(f"{t}={g:.4g}" for t, g in theta.items())
        self.notes.append(f"resumed profile {self.profile_path} ({len(self.history)} history entries): θ {shown}")
        others = [t for t in theta if t not in self.env.types]
        if others:
            self.notes.append(
                f"kept for other environments: {', '.join(others)} (not in environment {self.env.name})"
            )

    def _adopt_types(self, env: Environment) -> str:
        """Give theta a gamma for every type of env it lacks (env's gamma0); say which."""
        new = [t for t in env.types if t not in self.theta]
        for t in new:
            self.theta[t] = float(env.gamma0[t])
            self.gamma0.setdefault(t, float(env.gamma0[t]))
        if not new or (len(new) == len(env.types) and not self.history and not any(self.trials.values())):
            return ""
        shown = ", ".join(f"{t}={env.gamma0[t]:.4g}" for t in new)
        return f"environment {env.name} has types θ lacked; they start at its gamma0: {shown}"

    def _register(self, env: Environment) -> str:
        key = env.name
        if key in self.environments and self.environments[key].source != env.source:
            key = f"{env.name} ({env.source})"
        self.environments[key] = env
        self.trials.setdefault(key, [])
        return key

    # ---------------------------------------------------------------- parts

    @property
    def gamma(self) -> dict[str, float]:
        """theta for the current environment's types."""
        return {t: self.theta[t] for t in self.env.types}

    @property
    def current_trials(self) -> list[Trial]:
        return self.trials[self._key]

    def controller(self, env: Environment | None = None):
        from .controller import Controller

        env = env or self.env
        if env.source not in self._controllers:
            self._controllers[env.source] = Controller(env)
        return self._controllers[env.source]

    def interpreter(self, types: Sequence[str] | None = None):
        types = tuple(types or self.env.types)
        if types not in self._interpreters:
            base = self._base_interpreter
            if base is None:
                from .interpreter import Interpreter

                base = self._base_interpreter = Interpreter(types, model=self.model)
            self._interpreters[types] = base if tuple(base.types) == types else base.with_types(types)
        return self._interpreters[types]

    def load_model(self) -> None:
        """Load the sentence model now (raises the interpreter's ModelError)."""
        self.interpreter().load()

    # ---------------------------------------------------------------- changes

    def _entry(self, change: Change, **extra) -> Change:
        entry = {
            "index": len(self.history) + 1,
            "time": now(),
            "kind": change.kind,
            "environment": self.env.name,
            "prompt": None,
            "marker": change.marker,
            "note": change.note,
            "gamma_before": change.gamma_before,
            "gamma_after": change.gamma_after,
            "changed": change.changed,
            "trial": None,
            **extra,
        }
        self.history.append(entry)
        self._pending = len(self.history) - 1
        self.save()
        return Change(change.kind, change.gamma_before, change.gamma_after, change.marker, change.note,
                      change.notes, entry["index"])

    def interpret(self, prompt: str):
        """Only interpret: marker and theta after, without changing anything."""
        interpreter = self.interpreter()
        return interpreter.interpret(prompt, self.gamma, self.env.update_constant, gamma_min=GAMMA_MIN)

    def prompt(self, prompt: str) -> Change:
        """Interpret one sentence and update theta (raises the interpreter's PromptError)."""
        result = self.interpret(prompt)
        before = dict(self.theta)
        self.theta.update(result.gamma_after)
        change = Change("prompt", before, dict(self.theta), dict(result.marker), result.note)
        return self._entry(change, prompt=result.prompt)

    def set_gamma(self, name: str, value: float) -> Change:
        """Set one type's gamma directly (``/set vase=0.3``)."""
        name = " ".join(str(name).split())
        if name not in self.env.types:
            raise SessionError(
                f"no obstacle of type '{name}' in environment {self.env.name}; types are {', '.join(self.env.types)}"
            )
        if not (isinstance(value, (int, float)) and math.isfinite(value) and 0 < value <= 1):
            raise SessionError(f"gamma for {name} must lie in (0, 1]; got {value:g}")
        before = dict(self.theta)
        self.theta[name] = float(value)
        return self._entry(Change("set", before, dict(self.theta), note=f"{name} set to {value:g}"))

    def reset(self) -> Change:
        """theta back to gamma0 (the start values of every type)."""
        before = dict(self.theta)
        self.theta = {t: self.gamma0.get(t, g) for t, g in self.theta.items()}
        return self._entry(Change("reset", before, dict(self.theta), note="θ back to gamma0"))

    def undo(self) -> Change:
        """theta back to what it was before the last change still in effect; that
        history entry is marked ``undone``."""
        for entry in reversed(self.history):
            if entry.get("kind") in ("prompt", "set", "reset") and entry.get("changed") and not entry.get("undone"):
                break
        else:
            raise SessionError("nothing to undo")
        before = dict(self.theta)
        restored = entry.get("gamma_before") or {}
        for t, g in restored.items():
            if t in self.theta and isinstance(g, (int, float)) and 0 < g <= 1:
                self.theta[t] = float(g)
        entry["undone"] = True
        what = f"“{entry['prompt']}”" if entry.get("prompt") else entry.get("kind")
        change = Change("undo", before, dict(self.theta), note=f"undid entry {entry.get('index')} ({what})")
        return self._entry(change, undoes=entry.get("index"))

    def switch(self, name_or_path: str) -> Change:
        """Go to another environment, keeping theta (raises ConfigError)."""
        env = self.loader(name_or_path)
        before = dict(self.theta)
        self.env = env
        self._key = self._register(env)
        added = self._adopt_types(env) if any(t not in self.theta for t in env.types) else ""
        notes = (added,) if added else ()
        return self._entry(Change("env", before, dict(self.theta), note=added or f"now in environment {env.name}",
                                  notes=notes), source=env.source)

    # ---------------------------------------------------------------- trials

    def run_trial(self, prompt: str | None = None, draw: bool | None = None) -> Trial:
        """Run the next trial in the current environment with the current theta and
        draw the pictures; the trial is filed under the last change made."""
        entry = self.history[self._pending] if self._pending is not None else None
        if prompt is None and entry is not None:
            prompt = entry.get("prompt")
        marker = entry.get("marker") if entry is not None else None
        trials = self.current_trials
        gamma = self.gamma
        changed = not trials or trials[-1].gamma != gamma
        label = f"Trial {len(trials) + 1}"
        t0 = time.perf_counter()
        controller = self.controller()
        if self.runner is not None:
            episode = self.runner(self.env, gamma, controller, label)
        else:
            from .episode import run_episode

            episode = run_episode(self.env, gamma, controller=controller)
        t1 = time.perf_counter()
        note = entry.get("note", "") if entry is not None else ""
        trial = Trial(len(trials) + 1, self.env.name, gamma, prompt, marker, episode, changed=changed, note=note)
        trials.append(trial)
        pictures: dict[str, str] = {}
        if draw if draw is not None else self.draw:
            pictures = self.draw_pictures()
        t2 = time.perf_counter()
        trial = Trial(trial.number, trial.environment, trial.gamma, trial.prompt, trial.marker, episode,
                      pictures, changed, note, {"episode": t1 - t0, "pictures": t2 - t1})
        trials[-1] = trial
        if entry is None:
            entry = self._entry(Change("start", dict(self.theta), dict(self.theta), note="no prompt"))
            entry = self.history[-1]
        entry["trial"] = trial.summary(self.env)
        self._pending = None
        self.save()
        return trial

    def picture_paths(self, env: Environment | None = None) -> dict[str, Path]:
        env = env or self.env
        if self.out is None:
            raise SessionError("no output folder for pictures")
        name = slug(env.name)
        return {"map": self.out / f"map-{name}.png", "clearance": self.out / f"clearance-{name}.png"}

    def draw_pictures(self, key: str | None = None) -> dict[str, str]:
        """The map with every trial of the environment overlaid, and the clearance plot."""
        from .render import plot_clearance, plot_map

        key = key or self._key
        env = self.environments[key]
        trials = self.trials[key]
        episodes = [t.episode for t in trials]
        paths = self.picture_paths(env)
        map_labels = [t.label for t in trials]
        job = self._worker.submit(plot_map, env, episodes, paths["map"], map_labels) if self._worker else None
        plot_clearance(env, episodes, paths["clearance"], labels=[f"Trial {t.number}" for t in trials])
        drawn = False
        if job is not None:
            try:
                job.result(timeout=120)
                drawn = True
            except KeyboardInterrupt:
                raise
            except Exception:       # the worker failed or died: draw here from now on
                self._worker.close()
        if not drawn:
            plot_map(env, episodes, paths["map"], labels=map_labels)
        return {k: str(p) for k, p in paths.items()}

    def close(self) -> None:
        """Stop the picture process (if any); the session stays usable."""
        if self._worker is not None:
            self._worker.close()
            self._worker = None

    # ---------------------------------------------------------------- profile

    def to_profile(self) -> dict:
        return {
            "format": PROFILE_FORMAT,
            "created": self.created,
            "updated": now(),
            "environment": self.env.name,
            "theta": dict(self.theta),
            "gamma0": dict(self.gamma0),
            "history": self.history,
        }

    def save(self) -> Path | None:
        """Rewrite the profile atomically (no-op without a profile path)."""
        if self.profile_path is None:
            return None
        return write_atomic(self.profile_path, json.dumps(self.to_profile(), indent=1, ensure_ascii=False) + "\n")


def open_session(env: Environment, profile: Path | None, **kwargs) -> tuple[Session, list[str]]:
    """A session resuming ``profile`` when it can; an unreadable profile is moved
    aside (``<name>.bak-<timestamp>``) and a fresh one started.  A profile of
    another format version or for other obstacle types raises ProfileError
    (action ``refuse``) and is left untouched.  Returns the session and remarks."""
    remarks: list[str] = []
    try:
        session = Session(env, profile=profile, **kwargs)
    except ProfileError as exc:
        if exc.action != "backup" or profile is None:
            raise
        moved = backup_profile(Path(profile))
        remarks.append(f"{exc}; moved it to {moved} and started a fresh profile")
        session = Session(env, profile=profile, **kwargs)
    return session, remarks + session.notes


# -------------------------------------------------------------------- replay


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
