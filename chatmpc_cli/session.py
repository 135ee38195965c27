"""The personalization loop: prompt -> interpreter -> theta -> next trial.

A :class:`Session` holds the current environment, the parameter theta (one
barrier rate gamma per obstacle type), the trials run so far in each
environment, and the history of every change of theta (``history.py``).  The
changes themselves (a prompt through f_int and f_up, /set, /reset, /undo,
/env) are ``changes.py``'s; here are opening, running the trials and keeping
the profile.  With a profile path the history, theta and the updater's state
are kept in a JSON profile (``profile.py``), rewritten atomically after every
change, so a later session can resume where this one stopped.  The
controllers and the interpreter come from ``parts.py``, pictures from
``pictures.py``, outcome feedback from ``outcome.py``.

Nothing here prints: every method returns what happened, and the terminal
front end (``chat.py``) or the batch command (``replay``) shows it.
"""

from __future__ import annotations

import time
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Callable, Mapping, Sequence

from .changes import SessionError, ThetaChanges
from .environment import Environment
from .environment_file import load_environment
from .files import reason
from .history import HistoryEntry, now
from .interpreter.updater import DEFAULT_UPDATER, get_updater, state_from_dict, state_to_dict
from .outcome import of_trials
from .parts import Parts
from .pictures import PictureWorker, draw_trials, picture_paths
from .profile import Profile, open_or_back_up, read_profile, resume_profile, write_profile
from .trial import Trial

if TYPE_CHECKING:  # the control loop (cvxpy) is imported only when a trial runs
    from .episode import Episode

# Runs one episode: (environment, gamma, controller, label) -> Episode.
Runner = Callable[[Environment, Mapping[str, float], object, str], "Episode"]


class Session(ThetaChanges):
    """The personalization loop over one or more environments.

    ``theta`` holds a gamma for every obstacle type seen in this session (or
    its profile); each environment uses the gammas of its own types.  The
    controllers and the interpreter are ``parts`` (one controller per
    environment, one interpreter shared), which sessions may share.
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
        parts: Parts | None = None,
        updater: str | None = None,
        update_constant: float | None = None,
    ):
        self.out = Path(out) if out is not None else None
        self.profile_path = Path(profile) if profile is not None else None
        self.parts = parts if parts is not None else Parts(model, interpreter)
        self.updater = get_updater(DEFAULT_UPDATER if updater is None else updater)
        self.update_constant = update_constant     # one d for every type, instead of the environment's
        self.update_state: dict = {}               # the updater's per-type state (adaptive steps)
        self.runner = runner
        self.loader = loader
        self.draw = draw
        self.picture_tag = picture_tag      # file-name prefix of the pictures (replay-paper-, ...)
        self.picture_worker: PictureWorker | None = None   # the process drawing pictures off the interactive path
        self.env = env
        self.environments: dict[str, Environment] = {}
        self.trials: dict[str, list[Trial]] = {}
        self.history: list[HistoryEntry] = []
        self.created = now()
        self.notes: list[str] = []      # remarks from opening (profile resumed, types added)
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
            self.picture_worker = PictureWorker()

    # ---------------------------------------------------------------- opening

    def _resume(self, profile: Profile) -> None:
        resumed = resume_profile(profile, self.profile_path, self.env)
        self.theta, self.gamma0 = resumed.theta, resumed.gamma0
        self.update_state = state_from_dict(resumed.updater_state, "")
        self.history, self.created = list(profile.history), profile.created
        self.notes.extend(resumed.notes)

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

    @property
    def update_constants(self) -> dict[str, float]:
        """The updater's constant d per type of the current environment."""
        return self.updater.constants(self.env.update_constant, self.update_constant)

    def controller(self, env: Environment | None = None):
        return self.parts.controller(env or self.env)

    def interpreter(self, types: Sequence[str] | None = None):
        types = tuple(types or self.env.types)
        return self.parts.interpreter(types, self.env.aliases if types == tuple(self.env.types) else {})

    def load_model(self) -> None:
        """Load the sentence model now (raises the interpreter's ModelError)."""
        self.interpreter().load()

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
        asked = marker if entry is not None and entry.kind == "prompt" else None
        outcome = of_trials(asked, trials[-1] if trials else None, trial, self.env.types)
        trials.append(trial)              # drawn with the others
        pictures: dict[str, str] = {}
        if draw if draw is not None else self.draw:
            try:
                pictures = self.draw_pictures()
            except OSError as exc:
                self.warnings.append(f"pictures not written ({reason(exc)}); the trial is kept")
        t2 = time.perf_counter()
        trials[-1] = trial = replace(trial, pictures=pictures, seconds={"episode": t1 - t0, "pictures": t2 - t1},
                                     outcome=outcome)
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
        return draw_trials(env, self.trials[key], self.picture_paths(env), self.picture_worker)

    def close(self, timeout: float = 120.0) -> bool:
        """Write the newest pictures and stop the picture process (if any); the session
        stays usable.  False when some picture was not written within ``timeout``."""
        worker, self.picture_worker = self.picture_worker, None
        return worker.close(timeout) if worker is not None else True

    # ---------------------------------------------------------------- profile

    def to_profile(self) -> Profile:
        return Profile(dict(self.theta), dict(self.gamma0), tuple(self.history), self.created, self.env.name,
                       state_to_dict(self.update_state))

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
    """A session resuming ``profile`` when it can (``profile.open_or_back_up``: an unreadable
    one is moved aside, one of another format or types refused); the session and remarks."""
    session, remarks = open_or_back_up(lambda: Session(env, profile=profile, **kwargs), profile)
    return session, remarks + session.notes
