"""A replay's progress, trial by trial, so that an interrupted replay keeps what it finished.

``<out>/replay-progress.jsonl`` holds one JSON line naming the replay (the
hashes of the prompt file and the environment files, the start theta, the
model), then one line per finished trial: its record and what is needed to draw
it again.  Each line is flushed as the trial ends, so a Ctrl-C, a ``kill -9``
or a crash of the replay keeps every finished trial.  ``replay --resume``
reads the file, checks that it belongs to the same replay, and carries on
after the last finished trial; a complete replay removes the file.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Callable, Mapping, Sequence


from .files import json_text

PROGRESS_NAME = "replay-progress.jsonl"
FORMAT = 1


class ResumeError(ValueError):
    """A progress file that cannot be continued; the message says why."""


def fingerprint(prompts: Path, sources: Sequence[str], theta: Mapping[str, float] | None,
                model: str | None) -> dict:
    """What makes two replays the same replay."""
    return {
        "replay_progress": FORMAT,
        "prompts": str(prompts),
        "prompts_sha256": _sha256(prompts),
        "environments": [{"source": s, "sha256": _sha256(Path(s))} for s in sources],
        "theta": dict(theta) if theta is not None else None,
        "model": model,
    }


_WHAT = {"prompts": "prompt file", "prompts_sha256": "prompt file", "environments": "environments",
         "theta": "start θ", "model": "model", "updater": "updater", "update_constant": "update constant"}


def _differences(found, header: dict) -> str:
    """What differs between a progress file's first line and this replay's, in words."""
    if not isinstance(found, dict) or found.get("replay_progress") != header.get("replay_progress"):
        return "another format"
    keys = [k for k in dict.fromkeys([*header, *found]) if found.get(k) != header.get(k)]
    words = list(dict.fromkeys(_WHAT.get(k, k) for k in keys))
    return "other " + ", ".join(words)


def _sha256(path: Path) -> str | None:
    try:
        return hashlib.sha256(Path(path).read_bytes()).hexdigest()
    except OSError:
        return None


class Progress:
    """The progress file of one replay, open for appending."""

    def __init__(self, path: Path, header: dict, done: Sequence[dict] = ()):
        self.path = Path(path)
        self.header = header
        self.done = list(done)                 # entries found by resume, in order
        self._file = None

    @classmethod
    def start(cls, path: Path, header: dict) -> "Progress":
        progress = cls(path, header)
        progress._file = open(path, "w", encoding="utf-8")
        progress._write(header)
        return progress

    @classmethod
    def resume(cls, path: Path, header: dict) -> "Progress":
        """Continue ``path``; a line cut short by a kill is dropped.  Raises ResumeError."""
        try:
            raw = Path(path).read_bytes()
        except OSError as exc:
            raise ResumeError(f"{path}: cannot be read ({exc.strerror or exc})") from None
        good, entries, offset = 0, [], 0
        for k, line in enumerate(raw.split(b"\n")[:-1]):        # only complete lines
            offset += len(line) + 1
            try:
                data = json.loads(line)
            except ValueError:
                break
            if k == 0:
                if data != header:
                    raise ResumeError(f"{path} is the progress of another replay ({_differences(data, header)}); "
                                      "replay without --resume to start afresh")
            elif not _entry_ok(data):
                break
            else:
                entries.append(data)
            good = offset
        if good == 0:
            raise ResumeError(f"{path} is not the progress file of a replay; replay without --resume")
        progress = cls(path, header, entries)
        progress._file = open(path, "r+", encoding="utf-8")
        progress._file.truncate(good)
        progress._file.seek(good)
        return progress

    def add(self, run: int, record: dict, violation: Sequence[float]) -> None:
        self._write({"run": run, "record": record, "violation": [float(v) for v in violation]})

    def _write(self, data: dict) -> None:
        self._file.write(json_text(data, indent=None) + "\n")
        self._file.flush()

    def close(self) -> None:
        if self._file is not None:
            self._file.close()
            self._file = None

    def remove(self) -> None:
        self.close()
        try:
            os.unlink(self.path)
        except OSError:
            pass


def _entry_ok(data) -> bool:
    return (isinstance(data, dict) and isinstance(data.get("run"), int) and isinstance(data.get("record"), dict)
            and isinstance(data.get("violation"), list) and isinstance(data["record"].get("episode"), dict))


def episode_from_record(record: dict, violation: Sequence[float]):
    """The Episode a trial record describes (to draw it again and to carry on from it)."""
    from .episode import episode_from_dict

    return episode_from_dict(record["episode"], violation)


class Restorer:
    """A trial runner that gives back the finished trials of a resumed replay, in
    order, then runs the rest with ``live``; ``restored`` says which the last was."""

    def __init__(self, entries: Sequence[dict], live: Callable):
        self.entries = list(entries)
        self.live = live
        self.restored = False

    def __call__(self, env, gamma, controller, label):
        if not self.entries:
            self.restored = False
            return self.live(env, gamma, controller, label)
        entry = self.entries.pop(0)
        record = entry["record"]
        if record["episode"]["environment"] != env.name or record["gamma"] != dict(gamma):
            raise ResumeError(
                f"trial {record['trial']} in {record['environment']} ran with γ {record['gamma']}, but replaying "
                f"the prompt file now gives {dict(gamma)} in {env.name} (the prompts, environments or model "
                "changed); replay without --resume to start afresh")
        self.restored = True
        return episode_from_record(record, entry["violation"])
