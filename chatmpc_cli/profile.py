"""The profile: theta, its start values and its history, kept as JSON between sessions."""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path

from .files import write_atomic
from .history import HistoryEntry, HistoryError, now

PROFILE_FORMAT = 1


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

    def to_dict(self) -> dict:
        return {
            "format": PROFILE_FORMAT,
            "created": self.created,
            "updated": now(),
            "environment": self.environment,
            "theta": dict(self.theta),
            "gamma0": dict(self.gamma0),
            "history": [h.to_dict() for h in self.history],
        }


def read_profile(path: Path) -> Profile:
    """Read and check a profile; raise ProfileError with a one-line reason."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except IsADirectoryError:
        raise ProfileError(f"profile {path} is a folder, not a file", "refuse") from None
    except OSError as exc:
        raise ProfileError(f"profile {path} cannot be read ({exc.strerror or exc})", "refuse") from None
    try:
        data = json.loads(raw.decode("utf-8-sig"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        where = f" at line {exc.lineno}, column {exc.colno}" if isinstance(exc, json.JSONDecodeError) else ""
        raise ProfileError(f"profile {path} is not valid JSON{where}", "backup") from None
    except RecursionError:
        raise ProfileError(f"profile {path} is nested too deeply to be a ChatMPC profile", "backup") from None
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
    return Profile(
        theta={str(t): float(g) for t, g in theta.items()},
        gamma0={str(t): float(g) for t, g in gamma0.items()},
        history=entries,
        created=created if isinstance(created, str) and created else now(),
        environment=environment if isinstance(environment, str) else None,
    )


def write_profile(path: Path, profile: Profile) -> Path:
    """Write the profile atomically and durably."""
    return write_atomic(Path(path), json.dumps(profile.to_dict(), indent=1, ensure_ascii=False) + "\n")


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
