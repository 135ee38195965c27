"""The picture worker: a process that draws a chat's pictures, started by ``pictures.PictureWorker``.

    python -m chatmpc_cli.picture_worker      (jobs on standard input, reports on standard output)

Standard input carries length-prefixed pickled messages from the chat:
``("job", N, PictureJob)`` and ``("flush", N, None)``.  Standard output
answers one line per job: ``done N``, ``skipped N`` (a newer job for the same
pictures came first), ``failed N why``, and ``flushed N`` once everything sent
before flush N is drawn or skipped.

The worker lives exactly as long as the chat: when standard input closes (the
chat ended, however: /quit, a signal, or ``kill -9``) it draws what it was
last given and leaves; should the chat vanish while a drawing hangs, a
watchdog ends the worker anyway.  It runs in its own session (terminal
signals such as Ctrl-C are the chat's) and at a lower priority, so that it
never slows the interactive path.
"""

from __future__ import annotations

import os
import pickle
import struct
import sys
import threading
import time
from typing import Callable

WATCHDOG_SECONDS = 10.0      # how long the worker may outlive the chat to finish a drawing


class Latest:
    """Jobs waiting to be drawn: at most one per key, the newest; the end of input."""

    def __init__(self):
        self._jobs: dict[str, tuple[int, object]] = {}
        self._skipped: list[int] = []
        self._flushes: list[int] = []
        self._ended = False
        self._cond = threading.Condition()

    def put(self, number: int, job) -> None:
        with self._cond:
            old = self._jobs.pop(job.key, None)
            if old is not None:
                self._skipped.append(old[0])
            self._jobs[job.key] = (number, job)
            self._cond.notify_all()

    def flush(self, number: int) -> None:
        with self._cond:
            self._flushes.append(number)
            self._cond.notify_all()

    def end(self) -> None:
        with self._cond:
            self._ended = True
            self._cond.notify_all()

    def next(self) -> tuple[int | None, object, list[int], list[int]] | None:
        """Wait for work: (number, job, skipped, flushes) with the oldest key's newest job, or
        (None, None, skipped, flushes) when no job is left; None at the end of input."""
        with self._cond:
            while not (self._jobs or self._ended or self._flushes or self._skipped):
                self._cond.wait()
            skipped, self._skipped = self._skipped, []
            if self._jobs:
                number, job = self._jobs.pop(next(iter(self._jobs)))
                return number, job, skipped, []
            flushes, self._flushes = self._flushes, []
            if self._ended and not skipped and not flushes:
                return None
            return None, None, skipped, flushes


def serve(latest: Latest, report: Callable[[str, int, str], None]) -> None:
    """Draw the newest job of each key until the end of input, reporting every job and flush."""
    while (work := latest.next()) is not None:
        number, job, skipped, flushes = work
        for n in skipped:
            report("skipped", n, "")
        if job is not None:
            draw_reporting(number, job, report)
        for n in flushes:
            report("flushed", n, "")


def draw_reporting(number: int, job, report: Callable[[str, int, str], None]) -> None:
    """Draw one job and report what became of it."""
    try:
        from .pictures import draw

        draw(job)
    except Exception as exc:  # a picture that cannot be drawn must not end the chat's pictures
        text = " ".join(str(exc).split())[:200] or type(exc).__name__
        report("failed", number, f"{type(exc).__name__}: {text}")
    else:
        report("done", number, "")


def _read_messages(stream, latest: Latest) -> None:
    while True:
        head = stream.read(8)
        if len(head) < 8:
            break
        (size,) = struct.unpack(">Q", head)
        data = stream.read(size)
        if len(data) < size:
            break
        try:
            kind, number, job = pickle.loads(data)
        except Exception:
            continue
        if kind == "job":
            latest.put(number, job)
        elif kind == "flush":
            latest.flush(number)
    latest.end()


def _watch_parent(parent: int) -> None:
    """Leave at the latest WATCHDOG_SECONDS after the chat is gone, even mid-drawing."""
    while os.getppid() == parent:
        time.sleep(0.5)
    time.sleep(WATCHDOG_SECONDS)
    os._exit(0)


def main() -> int:
    try:
        os.nice(5)
    except OSError:
        pass
    parent = int(os.environ.get("CHATMPC_PARENT_PID", os.getppid()))
    threading.Thread(target=_watch_parent, args=(parent,), daemon=True).start()
    out = sys.stdout.buffer
    lock = threading.Lock()

    def report(word: str, number: int, message: str) -> None:
        with lock:
            try:
                out.write(f"{word} {number} {message}".rstrip().encode("utf-8") + b"\n")
                out.flush()
            except (OSError, ValueError):
                pass

    from . import render  # noqa: F401  (matplotlib loads now, not at the first picture)

    render._pyplot()
    latest = Latest()
    threading.Thread(target=_read_messages, args=(sys.stdin.buffer, latest), daemon=True).start()
    serve(latest, report)
    return 0


if __name__ == "__main__":
    sys.exit(main())
