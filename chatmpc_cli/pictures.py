"""A session's pictures: what to draw of its trials, where, and drawing them off the interactive path.

The map and the clearance plot of an environment are redrawn after every
trial.  In the chat they are drawn by a picture worker (``picture_worker.py``),
a separate process, so that the next prompt never waits for matplotlib; a
picture that a newer trial has superseded before the worker reached it is
skipped, and the newest pictures are always written before the chat ends
(:meth:`PictureWorker.close`).  The worker ends with the chat, however the
chat ends: it reads its jobs from a pipe and leaves when the pipe closes.
Where no process can be started, or the worker dies, the same jobs are drawn
by a thread of this process instead.
"""

from __future__ import annotations

import hashlib
import os
import pickle
import struct
import subprocess
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Sequence

from .drawing import TrialDrawing, mark_identical, run_name
from .environment import Environment
from .files import slug


@dataclass(frozen=True)
class PictureJob:
    """Draw the map and the clearance plot of one environment's trials."""

    key: str                               # a newer job with the same key supersedes this one
    env: Environment
    drawings: tuple[TrialDrawing, ...]
    paths: dict[str, str]                  # "map", "clearance" -> file
    title: str | None = None


def drawing_of(number: int, name: str, episode, prompt: str | None = None) -> TrialDrawing:
    """What the pictures show of one episode."""
    import numpy as np

    from .controller import VIOLATION_TOLERANCE

    softened = tuple(int(k) + 1 for k in np.flatnonzero(np.asarray(episode.violation) > VIOLATION_TOLERANCE))
    return TrialDrawing(number, name, dict(episode.gamma), prompt, np.asarray(episode.states)[:, :2].copy(),
                        np.asarray(episode.clearance), bool(episode.reached_goal), softened)


def trial_drawings(trials: Sequence) -> tuple[TrialDrawing, ...]:
    """The trials as the pictures draw them (which paths are identical is found where they are drawn)."""
    return tuple(drawing_of(t.number, f"Trial {t.number}", t.episode, t.prompt) for t in trials)


def picture_paths(out: Path, env: Environment, tag: str = "") -> dict[str, Path]:
    name = slug(env.name)
    return {"map": Path(out) / f"{tag}map-{name}.png", "clearance": Path(out) / f"{tag}clearance-{name}.png"}


def run_picture_path(out: Path, env: Environment, gamma: dict[str, float]) -> Path:
    """``run-A-vase0.2-toy0.4.png``: runs with other gammas never overwrite each other's picture."""
    parts = [f"{t}{g:g}" for t, g in gamma.items()]
    name = "-".join(parts)
    if len(parts) > 4 or len(name) > 60:
        digest = hashlib.sha1(repr(sorted(gamma.items())).encode()).hexdigest()[:10]
        name = "-".join(parts[:2]) + f"-and-{len(parts) - 2}-more-{digest}"
    return Path(out) / f"run-{slug(env.name)}-{slug(name)}.png"


def draw(job: PictureJob) -> dict[str, str]:
    """Draw a job here and now; returns the paths written."""
    from .render import plot_map
    from .render_clearance import plot_clearance

    drawings = mark_identical(job.drawings)
    plot_map(job.env, drawings, Path(job.paths["map"]), title=job.title)
    plot_clearance(job.env, drawings, Path(job.paths["clearance"]))
    return dict(job.paths)


def draw_run(env: Environment, episode, out: Path, path: Path | None = None) -> Path:
    """The map of a one-shot run, named (unless ``path`` is given: the name
    :func:`run_picture_path` gave, checked before the run) and labelled by its gammas."""
    from .render import plot_map

    d = drawing_of(0, run_name(dict(episode.gamma)), episode)
    return plot_map(env, [d], path or run_picture_path(out, env, dict(episode.gamma)))


def draw_trials(env: Environment, trials: Sequence, paths: dict[str, Path],
                worker: "PictureWorker | None" = None) -> dict[str, str]:
    """The map with every trial overlaid and the clearance plot: handed to the worker
    (returns at once) or drawn here.  Returns the paths."""
    job = PictureJob(str(paths["map"]), env, trial_drawings(trials), {k: str(p) for k, p in paths.items()})
    if worker is not None:
        worker.submit(job)
        return dict(job.paths)
    return draw(job)


# ---------------------------------------------------------------- the worker's client


def _frame(message) -> bytes:
    data = pickle.dumps(message, protocol=pickle.HIGHEST_PROTOCOL)
    return struct.pack(">Q", len(data)) + data


def _environment() -> dict:
    """The worker imports this very package, whatever sys.path made it importable here."""
    env = dict(os.environ)
    root = str(Path(__file__).resolve().parents[1])
    env["PYTHONPATH"] = os.pathsep.join(p for p in (root, env.get("PYTHONPATH")) if p)
    env["MPLBACKEND"] = "Agg"
    env["CHATMPC_PARENT_PID"] = str(os.getpid())
    return env


@dataclass
class Record:
    """What became of one submitted job."""

    job: PictureJob
    submitted: float
    state: str = "pending"                 # pending, done, skipped, failed
    finished: float | None = None
    error: str = ""
    by: str = "worker"                     # worker or thread


class PictureWorker:
    """Draws submitted jobs in a separate process; newest per key first, superseded ones skipped."""

    def __init__(self, spawn: bool = True):
        self.records: dict[int, Record] = {}
        self.problems: list[str] = []      # one line per picture that could not be drawn
        self._ids = 0
        self._lock = threading.Condition()
        self._process: subprocess.Popen | None = None
        self._thread: "ThreadDrawer | None" = None
        self._flushed: set[int] = set()
        self._spawn = spawn                # the process starts at the first job, off the chat's start

    def _start(self) -> None:
        self._spawn = False
        try:
            self._process = subprocess.Popen(
                [sys.executable, "-m", "chatmpc_cli.picture_worker"], stdin=subprocess.PIPE,
                stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, env=_environment(), start_new_session=True)
        except OSError:
            self._process = None
        else:
            threading.Thread(target=self._read, args=(self._process,), name="pictures-reader", daemon=True).start()

    @property
    def pid(self) -> int | None:
        return self._process.pid if self._process is not None else None

    @property
    def alive(self) -> bool:
        return self._process is not None and self._process.poll() is None

    def submit(self, job: PictureJob) -> int:
        with self._lock:
            self._ids += 1
            number = self._ids
            self.records[number] = Record(job, time.perf_counter())
            for other, record in self.records.items():    # the worker will skip it: say so now
                if other != number and record.state == "pending" and record.job.key == job.key:
                    record.state, record.finished = "skipped", time.perf_counter()
        if not self._send(("job", number, job)):
            self._fallback().submit(number, job)
        return number

    def _send(self, message) -> bool:
        if self._spawn:
            self._start()
        process = self._process
        if process is None or self._thread is not None:
            return False
        try:
            process.stdin.write(_frame(message))
            process.stdin.flush()
            return True
        except (OSError, ValueError):
            self._lost()
            return False

    def _read(self, process: subprocess.Popen) -> None:
        """Reports from the worker: ``done N``, ``skipped N``, ``failed N message``, ``flushed N``."""
        for raw in process.stdout:
            word, _, rest = raw.decode("utf-8", "replace").strip().partition(" ")
            number, _, message = rest.partition(" ")
            if number.isdigit():
                self._report(word, int(number), message)
        self._lost()

    def _report(self, word: str, number: int, message: str = "", by: str = "worker") -> None:
        with self._lock:
            if word == "flushed":
                self._flushed.add(number)
            elif number in self.records:
                record = self.records[number]
                if record.state != "done":
                    record.state, record.finished, record.by = word, time.perf_counter(), by
                if word == "failed":
                    record.error = message
                    self.problems.append(f"{Path(record.job.paths['map']).name}: {message}")
            self._lock.notify_all()

    def _lost(self) -> None:
        """The worker is gone (died, killed, or closed): pending jobs go to a thread here."""
        with self._lock:
            if self._thread is not None or self._process is None:
                return
            pending = {r.job.key: (n, r.job) for n, r in sorted(self.records.items()) if r.state == "pending"}
            drawer = self._fallback()
        for number, job in pending.values():
            drawer.submit(number, job)

    def _fallback(self) -> "ThreadDrawer":
        with self._lock:
            if self._thread is None:
                self._thread = ThreadDrawer(lambda word, n, msg: self._report(word, n, msg, by="thread"))
            return self._thread

    def pending(self) -> list[int]:
        with self._lock:
            return [n for n, r in self.records.items() if r.state == "pending"]

    def flush(self, timeout: float = 120.0) -> bool:
        """Wait until every job is drawn or superseded; False if that took longer than ``timeout``."""
        if not self.records:
            return True
        deadline = time.monotonic() + timeout
        with self._lock:
            self._ids += 1
            marker = self._ids
        if not self._send(("flush", marker, None)):
            self._fallback()
        with self._lock:
            while self.pending() and time.monotonic() < deadline:
                if self._thread is None and not self.alive:
                    break
                self._lock.wait(0.05)
        if self.pending() and not self.alive:     # died while we waited: the thread takes over
            self._lost()
            with self._lock:
                while self.pending() and time.monotonic() < deadline:
                    self._lock.wait(0.05)
        return not self.pending()

    def close(self, timeout: float = 120.0) -> bool:
        """Write the newest pictures, then end the worker; True when nothing was left undrawn."""
        ok = self.flush(timeout)
        process, self._process = self._process, None
        if process is not None:
            try:
                process.stdin.close()
            except OSError:
                pass
            try:
                process.wait(timeout=5)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait(timeout=5)
        if self._thread is not None:
            self._thread.close()
        return ok


class ThreadDrawer:
    """The same drawing, newest job per key first, by a thread of this process."""

    def __init__(self, report: Callable[[str, int, str], None]):
        from .picture_worker import Latest

        self._latest = Latest()
        self._report = report
        self._thread = threading.Thread(target=self._run, name="pictures", daemon=True)
        self._thread.start()

    def submit(self, number: int, job: PictureJob) -> None:
        self._latest.put(number, job)

    def _run(self) -> None:
        from .picture_worker import serve

        serve(self._latest, self._report)

    def close(self) -> None:
        self._latest.end()
        self._thread.join(timeout=120)
