"""The profile: theta, its start values and its history, kept as JSON between sessions.

One profile has one writer at a time: a session holds :class:`ProfileLock`, an
advisory lock (``flock``) on a file beside the profile, which the system
releases when the process ends however it ends, so a second session on the
same profile is refused with a message naming the first.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path
from typing import Callable, TypeVar

from .files import NotRegularFile, json_text, reason, write_atomic
from .history import HistoryEntry, HistoryError, now
from .inputs import read_input
from .theta import GAMMA_MAX, GAMMA_MIN, by_type

T = TypeVar("T")

PROFILE_FORMAT = 1
MAX_PROFILE_BYTES = 64 << 20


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
class Profile:
    theta: dict[str, float]
    gamma0: dict[str, float]
    history: tuple[HistoryEntry, ...] = ()
    created: str = field(default_factory=now)
    environment: str | None = None
    updater_state: dict = field(default_factory=dict)   # the adaptive updater's steps per type

    def to_dict(self) -> dict:
        out = {
            "format": PROFILE_FORMAT,
            "created": self.created,
            "updated": now(),
            "environment": self.environment,
            "theta": dict(self.theta),
            "gamma0": dict(self.gamma0),
            "history": [h.to_dict() for h in self.history],
        }
        if self.updater_state:
            out["updater_state"] = dict(self.updater_state)
        return out


def read_profile(path: Path) -> Profile:
    """Read and check a profile; raise ProfileError with a one-line reason."""
    path = Path(path)
    try:
        raw = read_input(path, MAX_PROFILE_BYTES, "a profile")
    except NotRegularFile as exc:
        what = "is a folder, not a file" if os.path.isdir(path) else exc.strerror
        raise ProfileError(f"profile {path} {what}", "refuse") from None
    except OSError as exc:
        raise ProfileError(f"profile {path} cannot be read ({reason(exc)})", "refuse") from None
    try:
        data = json.loads(raw.decode("utf-8-sig"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        where = f" at line {exc.lineno}, column {exc.colno}" if isinstance(exc, json.JSONDecodeError) else ""
        raise ProfileError(f"profile {path} is not valid JSON{where}", "backup") from None
    except RecursionError:
        raise ProfileError(f"profile {path} is nested too deeply to be a ChatMPC profile", "backup") from None
    except ValueError:          # a whole number of thousands of digits
        raise ProfileError(f"profile {path} holds a number too long to read", "backup") from None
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
    for name, value in (("theta", theta), ("gamma0", gamma0)):
        if not isinstance(value, dict) or not value:
            raise ProfileError(f"profile {path}: field '{name}' must be a mapping of type to gamma", "backup")
        for t, g in value.items():
            if isinstance(g, bool) or not isinstance(g, (int, float)) or not (0 < g <= 1):
                raise ProfileError(
                    f"profile {path}: field '{name}.{t}' must be a number in (0, 1]; got {g!r}", "backup"
                )
    history = data.get("history", [])
    if not isinstance(history, list):
        raise ProfileError(f"profile {path}: field 'history' must be a list of entries", "backup")
    try:
        entries = tuple(HistoryEntry.from_dict(h, f"history[{k}]") for k, h in enumerate(history))
    except HistoryError as exc:
        raise ProfileError(f"profile {path}: {exc}", "backup") from None
    created = data.get("created")
    environment = data.get("environment")
    updater_state = data.get("updater_state", {})
    if not isinstance(updater_state, dict):
        raise ProfileError(f"profile {path}: field 'updater_state' must be a mapping of type to state", "backup")
    return Profile(
        theta={str(t): float(g) for t, g in theta.items()},
        gamma0={str(t): float(g) for t, g in gamma0.items()},
        history=entries,
        created=created if isinstance(created, str) and created else now(),
        environment=environment if isinstance(environment, str) else None,
        updater_state=updater_state,
    )


def write_profile(path: Path, profile: Profile) -> Path:
    """Write the profile atomically and durably (through a symlink to its target)."""
    return write_atomic(Path(path), json_text(profile.to_dict()) + "\n")


def backup_profile(path: Path) -> Path:
    """Move a profile aside as ``<name>.bak-<timestamp>``; return the new path.
    For a symlink, its target is moved (the link then names the fresh profile)."""
    path = Path(os.path.realpath(path))
    stamp = datetime.now().strftime("%Y%m%d-%H%M%S")
    target = path.with_name(f"{path.name}.bak-{stamp}")
    n = 1
    while target.exists():
        n += 1
        target = path.with_name(f"{path.name}.bak-{stamp}-{n}")
    os.replace(path, target)
    return target


def open_or_back_up(open_: Callable[[], T], profile: Path | None) -> tuple[T, list[str]]:
    """``open_()`` (a session on ``profile``); when the profile is unreadable it is moved
    aside (``<name>.bak-<timestamp>``) and ``open_()`` starts afresh.  A ProfileError whose
    action is ``refuse`` (another format version, other obstacle types) propagates, the
    profile untouched.  Returns what ``open_`` gave and the remarks."""
    try:
        return open_(), []
    except ProfileError as exc:
        if exc.action != "backup" or profile is None:
            raise
        moved = backup_profile(Path(profile))
        return open_(), [f"{exc}; moved it to {moved} and started a fresh profile"]


@dataclass(frozen=True)
class Resumed:
    """What a session takes from a profile, and what it says about it."""

    theta: dict[str, float]
    gamma0: dict[str, float]
    updater_state: dict
    notes: tuple[str, ...]


def resume_profile(profile: Profile, path: Path, env) -> Resumed:
    """theta from a profile for environment ``env``: each gamma held within the bounds, the
    updater's state checked; ProfileError when the profile shares no type with env."""
    from .interpreter.updater import state_from_dict

    theta, gamma0, state = (_by_type(profile, path, name, env.types) for name in ("theta", "gamma0", "updater_state"))
    if not any(t in theta for t in env.types):
        raise ProfileError(
            f"profile {path} is for obstacle types {', '.join(theta)}; environment "
            f"{env.name} has {', '.join(env.types)} (choose another --profile or --env)",
            "refuse",
        )
    try:
        state_from_dict(state, "updater_state")
        for k, h in enumerate(profile.history):
            state_from_dict(h.updater_state, f"history[{k}].updater_state")
    except ValueError as exc:
        raise ProfileError(f"profile {path}: {exc}", "backup") from None
    held = {t: min(max(g, GAMMA_MIN), GAMMA_MAX) for t, g in theta.items()}
    shown = ", ".join(f"{t}={g:.4g}" for t, g in held.items())
    trials = sum(1 for h in profile.history if h.trial is not None)
    notes = [f"resumed profile {path} ({trials} trials): θ {shown}"]
    raised = [t for t, g in theta.items() if g < GAMMA_MIN]
    if raised:
        notes.append(f"γ of {', '.join(raised)} raised to the lower bound {GAMMA_MIN:g}")
    others = [t for t in theta if t not in env.types]
    if others:
        notes.append(f"kept for other environments: {', '.join(others)} (not in environment {env.name})")
    return Resumed(held, {**held, **gamma0}, state, tuple(notes))


def _by_type(profile: Profile, path: Path, name: str, types) -> dict:
    """The profile's field ``name`` with its keys spelled as the environment's types, whatever
    their case (``theta.by_type``); the keys of other environments' types kept as they are."""
    mapping = getattr(profile, name)
    try:
        named, others = by_type(mapping, types)
    except ValueError as exc:
        raise ProfileError(f"profile {path}: field '{name}': {exc}", "backup") from None
    return {**named, **{k: mapping[k] for k in others}}


class ProfileLock:
    """One writer per profile: an advisory lock on ``.<name>.lock`` beside the
    profile's target (a symlinked profile shares its target's lock).

    ``acquire`` raises ProfileError (action ``refuse``) naming the process that
    holds it.  The lock file holds that process's id and command, and is
    removed on release; the system drops the lock itself when the process
    ends, also on ``kill -9``, so a lock never outlives its session.
    """

    def __init__(self, profile: Path, holder: str = "chatmpc"):
        target = Path(os.path.realpath(profile))
        self.profile = Path(profile)
        self.path = target.with_name(f".{target.name}.lock")
        self.holder = holder
        self._fd: int | None = None

    def acquire(self) -> "ProfileLock":
        import fcntl

        self.path.parent.mkdir(parents=True, exist_ok=True)
        for _ in range(10):     # the file may be removed by its last holder between open and lock
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW, 0o644)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                other = os.read(fd, 200).decode("utf-8", "replace").split("\n")
                os.close(fd)
                who = f"{other[1]} (pid {other[0]})" if len(other) > 1 and other[0].isdigit() else "another process"
                raise ProfileError(f"profile {self.profile} is in use by {who}; leave that session first, "
                                   "or use another --profile", "refuse") from None
            except OSError:
                os.close(fd)
                raise
            if _same_file(fd, self.path):
                os.ftruncate(fd, 0)
                os.write(fd, f"{os.getpid()}\n{self.holder}\n".encode())
                self._fd = fd
                return self
            os.close(fd)
        raise ProfileError(f"profile {self.profile}: its lock {self.path} keeps changing", "refuse")

    def release(self) -> None:
        fd, self._fd = self._fd, None
        if fd is None:
            return
        try:
            if _same_file(fd, self.path):
                os.unlink(self.path)
        except OSError:
            pass
        os.close(fd)

    def __enter__(self) -> "ProfileLock":
        return self.acquire()

    def __exit__(self, *exc) -> None:
        self.release()


def _same_file(fd: int, path: Path) -> bool:
    try:
        a, b = os.fstat(fd), os.stat(path, follow_symlinks=False)
    except OSError:
        return False
    return (a.st_dev, a.st_ino) == (b.st_dev, b.st_ino)
