"""The personalization loop: prompt -> interpreter -> theta -> next trial.

A :class:`Session` holds the current environment, the parameter theta (one
barrier rate gamma per obstacle type), the trials run so far in each
environment, and the history of every change of theta (``history.py``).  With
a profile path the history and theta are kept in a JSON profile
(``profile.py``), rewritten atomically after every change, so a later session
can resume where this one stopped.  Pictures are drawn by ``pictures.py``.

Nothing here prints: every method returns what happened, and the terminal
front end (``chat.py``) or the batch command (``replay``) shows it.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Callable, Mapping, Sequence

from .environment import Environment, load_environment
from .files import reason
from .history import HistoryEntry, now
from .pictures import PictureWorker, draw_trials, picture_paths
from .profile import Profile, ProfileError, backup_profile, read_profile, write_profile
from .theta import GAMMA_MAX, GAMMA_MIN, gamma_problem, match_type
from .trial import Trial

if TYPE_CHECKING:  # the control loop (cvxpy) is imported only when a trial runs
    from .episode import Episode

# Runs one episode: (environment, gamma, controller, label) -> Episode.
Runner = Callable[[Environment, Mapping[str, float], object, str], "Episode"]


class SessionError(ValueError):
    """A request the session cannot carry out; the message says why, in one line."""


@dataclass(frozen=True)
class Change:
    """What one command did to theta: the history entry it made, and remarks."""

    entry: HistoryEntry
    notes: tuple[str, ...] = ()      # extra remarks (types added, kept, ...)

    @property
    def kind(self) -> str:
        return self.entry.kind

    @property
    def gamma_before(self) -> dict[str, float]:
        return self.entry.gamma_before

    @property
    def gamma_after(self) -> dict[str, float]:
        return self.entry.gamma_after

    @property
    def marker(self) -> dict[str, int] | None:
        return self.entry.marker

    @property
    def note(self) -> str:
        return self.entry.note

    @property
    def changed(self) -> bool:
        return self.entry.changed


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
        picture_tag: str = "",
    ):
        self.out = Path(out) if out is not None else None
        self.profile_path = Path(profile) if profile is not None else None
        self.model = model
        self.runner = runner
        self.loader = loader
        self.draw = draw
        self.picture_tag = picture_tag      # file-name prefix of the pictures (replay-paper-, ...)
        self._worker: PictureWorker | None = None
        self.env = env
        self.environments: dict[str, Environment] = {}
        self.trials: dict[str, list[Trial]] = {}
        self.history: list[HistoryEntry] = []
        self.created = now()
        self.notes: list[str] = []      # remarks from opening (profile resumed, types added)
        self._controllers: dict[str, object] = {}
        self._interpreters: dict[tuple[str, ...], object] = {}
        self._base_interpreter = interpreter
        self._pending: int | None = None   # history entry waiting for its trial
        self.unsaved: str | None = None     # why the last save of the profile failed
        self.warnings: list[str] = []       # failed writes, for the front end to say once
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
        if parallel_pictures:
            self._worker = PictureWorker()

    # ---------------------------------------------------------------- opening

    def _resume(self, profile: Profile) -> None:
        theta = profile.theta
        shared = [t for t in self.env.types if t in theta]
        if not shared:
            raise ProfileError(
                f"profile {self.profile_path} is for obstacle types {', '.join(theta)}; environment "
                f"{self.env.name} has {', '.join(self.env.types)} (choose another --profile or --env)",
                "refuse",
            )
        self.theta = {t: min(max(g, GAMMA_MIN), GAMMA_MAX) for t, g in theta.items()}
        self.gamma0 = {**self.theta, **profile.gamma0}
        self.history = list(profile.history)
        self.created = profile.created
        shown = ", ".join(f"{t}={g:.4g}" for t, g in self.theta.items())
        trials = sum(1 for h in self.history if h.trial is not None)
        self.notes.append(f"resumed profile {self.profile_path} ({trials} trials): θ {shown}")
        raised = [t for t, g in theta.items() if g < GAMMA_MIN]
        if raised:
            self.notes.append(f"γ of {', '.join(raised)} raised to the lower bound {GAMMA_MIN:g}")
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
        aliases = self.env.aliases if types == tuple(self.env.types) else {}
        key = (types, tuple(sorted(aliases.items())))
        if key not in self._interpreters:
            base = self._base_interpreter
            if base is None:
                from .interpreter import Interpreter

                base = self._base_interpreter = Interpreter(types, model=self.model, aliases=aliases)
            same = tuple(base.types) == types and dict(getattr(base, "aliases", {})) == dict(aliases)
            other = base.with_types(types, aliases) if aliases else base.with_types(types)
            self._interpreters[key] = base if same else other
        return self._interpreters[key]

    def load_model(self) -> None:
        """Load the sentence model now (raises the interpreter's ModelError)."""
        self.interpreter().load()

    # ---------------------------------------------------------------- changes

    def _record(self, kind: str, before: Mapping[str, float], *, notes: Sequence[str] = (), **fields) -> Change:
        entry = HistoryEntry(
            index=len(self.history) + 1, kind=kind, environment=self.env.name, gamma_before=dict(before),
            gamma_after=dict(self.theta), time=now(), **fields,
        )
        self.history.append(entry)
        self._pending = len(self.history) - 1
        self._autosave()
        return Change(entry, tuple(notes))

    def interpret(self, prompt: str):
        """Only interpret: marker and theta after, without changing anything."""
        interpreter = self.interpreter()
        return interpreter.interpret(prompt, self.gamma, self.env.update_constant)

    def prompt(self, prompt: str, confirm: Callable[[str], bool] | None = None) -> Change:
        """Interpret one sentence and update theta (raises the interpreter's PromptError).

        An unsure reading (its ``question`` set, e.g. "Keep further from the
        aquarium?") is applied only when ``confirm(question)`` answers yes; on no,
        or with no ``confirm``, theta stays and the note says why."""
        result = self.interpret(prompt)
        if getattr(result, "question", None) is not None:
            if confirm is None:
                result = result.unapplied(f"unsure, and not confirmed ({result.question})")
            elif confirm(result.question):
                result = dataclasses.replace(result, note=f"{result.note}; confirmed: {result.question}")
            else:
                result = result.unapplied(f"answered no to: {result.question}")
        before = dict(self.theta)
        self.theta.update(result.gamma_after)
        return self._record("prompt", before, prompt=result.prompt, marker=dict(result.marker), note=result.note)

    def set_gamma(self, name: str, value: float) -> Change:
        """Set one type's gamma directly (``/set vase=0.3``); the type's case does not matter."""
        shown = " ".join(str(name).split())
        t = match_type(shown, self.env.types)
        if t is None:
            raise SessionError(
                f"no obstacle of type '{shown}' in environment {self.env.name}; types are {', '.join(self.env.types)}"
            )
        problem = gamma_problem(value)
        if problem:
            raise SessionError(f"gamma for {t} {problem}")
        before = dict(self.theta)
        self.theta[t] = float(value)
        return self._record("set", before, note=f"{t} set to {value:g}")

    def reset(self) -> Change:
        """theta back to gamma0 (the start values of every type)."""
        before = dict(self.theta)
        self.theta = {t: self.gamma0.get(t, g) for t, g in self.theta.items()}
        return self._record("reset", before, note="θ back to gamma0")

    def undo(self) -> Change:
        """theta back to what it was before the last change still in effect; that
        history entry is marked ``undone``."""
        for k in range(len(self.history) - 1, -1, -1):
            entry = self.history[k]
            if entry.undoable:
                break
        else:
            raise SessionError("nothing to undo")
        before = dict(self.theta)
        for t, g in entry.gamma_before.items():
            if t in self.theta:
                self.theta[t] = min(max(g, GAMMA_MIN), GAMMA_MAX)
        self.history[k] = entry.marked_undone()
        what = f"“{entry.prompt}”" if entry.prompt else f"/{entry.kind}"
        trial = entry.trial_number
        at = f" (the change before Trial {trial})" if trial is not None else ""
        return self._record("undo", before, note=f"undid {what}{at}", undoes=entry.index)

    def switch(self, name_or_path: str) -> Change:
        """Go to another environment, keeping theta (raises ConfigError)."""
        env = self.loader(name_or_path)
        before = dict(self.theta)
        self.env = env
        self._key = self._register(env)
        added = self._adopt_types(env) if any(t not in self.theta for t in env.types) else ""
        notes = (added,) if added else ()
        return self._record("env", before, notes=notes, note=added or f"now in environment {env.name}",
                            source=env.source)

    # ---------------------------------------------------------------- trials

    def run_trial(self, prompt: str | None = None, draw: bool | None = None) -> Trial:
        """Run the next trial in the current environment with the current theta and
        draw the pictures; the trial is filed under the last change made."""
        entry = self.history[self._pending] if self._pending is not None else None
        if prompt is None and entry is not None:
            prompt = entry.prompt
        marker = entry.marker if entry is not None else None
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
        note = entry.note if entry is not None else ""
        trial = Trial(len(trials) + 1, self.env.name, gamma, prompt, marker, episode, changed=changed, note=note)
        trials.append(trial)
        pictures: dict[str, str] = {}
        if draw if draw is not None else self.draw:
            try:
                pictures = self.draw_pictures()
            except OSError as exc:
                self.warnings.append(f"pictures not written ({reason(exc)}); the trial is kept")
        t2 = time.perf_counter()
        trial = Trial(trial.number, trial.environment, trial.gamma, trial.prompt, trial.marker, episode,
                      pictures, changed, note, {"episode": t1 - t0, "pictures": t2 - t1})
        trials[-1] = trial
        if entry is None:
            self._record("start", self.theta, note="no prompt")
        k = self._pending
        self.history[k] = self.history[k].with_trial(trial.summary(self.env))
        self._pending = None
        self._autosave()
        return trial

    def picture_paths(self, env: Environment | None = None) -> dict[str, Path]:
        if self.out is None:
            raise SessionError("no output folder for pictures")
        return picture_paths(self.out, env or self.env, self.picture_tag)

    def draw_pictures(self, key: str | None = None) -> dict[str, str]:
        """The map with every trial of the environment overlaid, and the clearance plot."""
        key = key or self._key
        env = self.environments[key]
        return draw_trials(env, self.trials[key], self.picture_paths(env), self._worker)

    @property
    def picture_worker(self) -> PictureWorker | None:
        """The process drawing the pictures off the interactive path, if any."""
        return self._worker

    def close(self, timeout: float = 120.0) -> bool:
        """Write the newest pictures and stop the picture process (if any); the session
        stays usable.  False when some picture was not written within ``timeout``."""
        worker, self._worker = self._worker, None
        return worker.close(timeout) if worker is not None else True

    # ---------------------------------------------------------------- profile

    def to_profile(self) -> Profile:
        return Profile(dict(self.theta), dict(self.gamma0), tuple(self.history), self.created, self.env.name)

    def save(self) -> Path | None:
        """Rewrite the profile atomically (no-op without a profile path); raises OSError."""
        if self.profile_path is None:
            return None
        path = write_profile(self.profile_path, self.to_profile())
        if self.unsaved:
            self.warnings.append(f"profile {self.profile_path} saved again, with the changes not saved before")
        self.unsaved = None
        return path

    def _autosave(self) -> None:
        """Save after a change.  A failed save (disk full, no permission) leaves the
        previous profile as it was and keeps the change here for the next save;
        ``unsaved`` and ``warnings`` say so."""
        try:
            self.save()
        except OSError as exc:
            if self.unsaved is None:
                self.warnings.append(f"profile {self.profile_path} not saved ({reason(exc)}); the change is kept "
                                     "and saved with the next one")
            self.unsaved = reason(exc)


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
