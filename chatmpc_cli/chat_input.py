"""What the chat waits for: lines typed (Ctrl-C clears one), the sentence model loading behind, and signals.

* :func:`line_reader` yields the lines typed, with line editing and history
  (prompt_toolkit) on a terminal and plain lines from a pipe.  On a terminal,
  Ctrl-C clears the line being typed and yields :data:`CTRL_C`; the chat
  leaves on a second Ctrl-C in a row (or Ctrl-D).  From a pipe, Ctrl-C
  raises KeyboardInterrupt as usual.
* :class:`ModelLoader` loads the sentence model in a thread of this process
  while Trial 1 is read and the first sentence typed; a sentence entered
  before it is ready waits for it.  A thread, not a process: the model must
  live where the interpreter runs, and it starts only once Trial 1 is shown,
  so it never competes with the start of the chat.
* :func:`leave_on_signals` turns SIGTERM and SIGHUP into :class:`Leave`, so
  that the chat ends as on /quit: pictures written, profile saved.
"""

from __future__ import annotations

import signal
import sys
import threading
from pathlib import Path
from typing import Iterator

PROMPT = "chatmpc> "
CTRL_C = object()        # yielded by line_reader when Ctrl-C cleared the line


class Leave(BaseException):
    """SIGTERM or SIGHUP: end the chat now, as on /quit."""

    def __init__(self, name: str, number: int):
        super().__init__(name)
        self.name = name
        self.number = number          # the signal: the chat exits with status 128 + number


def leave_on_signals() -> None:
    """Raise Leave in the main thread on SIGTERM and SIGHUP; once (a second signal is ignored)."""

    def handler(number, frame):
        for s in (signal.SIGTERM, signal.SIGHUP):
            signal.signal(s, signal.SIG_IGN)
        leave = Leave({signal.SIGTERM: "terminated", signal.SIGHUP: "hung up"}.get(number, "signal"), number)
        if not _leave_prompt(leave):
            raise leave

    for s in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(s, handler)


def _leave_prompt(leave: Leave) -> bool:
    """End a running prompt_toolkit prompt with `leave`, raised from its prompt() call.

    Raised straight from the handler, the exception may land inside one of the
    event loop's callbacks; asyncio then reports it as an "unhandled exception
    in event loop" and prompt_toolkit waits for Enter instead of leaving."""
    if "prompt_toolkit" not in sys.modules:
        return False
    from prompt_toolkit.application.current import get_app_or_none

    app = get_app_or_none()
    if app is None or not app.is_running or app.future is None or app.future.done():
        return False
    app.loop.call_soon_threadsafe(lambda: app.future.done() or app.exit(exception=leave))
    return True


def is_terminal(stdin=None) -> bool:
    stdin = stdin or sys.stdin
    return stdin.isatty() and sys.stdout.isatty()


def line_reader(history_file: Path | None, stdin=None) -> Iterator[object]:
    """Lines typed by the user (None for a line that is not UTF-8, CTRL_C for a cleared line);
    ends at end of input."""
    stdin = stdin or sys.stdin
    if is_terminal(stdin):
        yield from _terminal_lines(history_file)
    else:
        yield from _piped_lines(stdin)


def _terminal_lines(history_file: Path | None) -> Iterator[object]:
    from prompt_toolkit import PromptSession
    from prompt_toolkit.history import FileHistory, InMemoryHistory

    history = InMemoryHistory()
    if history_file is not None:
        try:
            history_file.parent.mkdir(parents=True, exist_ok=True)
            history_file.touch()
            history = FileHistory(str(history_file))
        except OSError:
            pass
    prompt_session = PromptSession(history=history)
    while True:
        try:
            yield prompt_session.prompt(PROMPT)
        except KeyboardInterrupt:
            yield CTRL_C
        except EOFError:
            return


def _piped_lines(stdin) -> Iterator[object]:
    raw = getattr(stdin, "buffer", None)
    while True:
        if raw is None:
            line = stdin.readline()
            if not line:
                return
        else:
            data = raw.readline()
            if not data:
                return
            try:
                line = data.decode("utf-8")
            except UnicodeDecodeError:
                yield None
                continue
        yield line.rstrip("\r\n")


class ModelLoader:
    """The session's sentence model, loaded by a background thread."""

    def __init__(self, session):
        self.session = session
        self.error: Exception | None = None
        self._done = threading.Event()
        self._thread: threading.Thread | None = None

    def start(self) -> None:
        if self._thread is None:
            self._thread = threading.Thread(target=self._load, name="sentence-model", daemon=True)
            self._thread.start()

    def _load(self) -> None:
        from .interpreter import ModelError

        try:
            self.session.load_model()
        except ModelError as exc:
            self.error = exc
        except Exception as exc:  # anything else inside the libraries: one line for the user
            self.error = ModelError(f"cannot load the sentence model ({type(exc).__name__}: {exc})")
        finally:
            self._done.set()

    @property
    def ready(self) -> bool:
        return self._done.is_set()

    @property
    def loading(self) -> bool:
        """Started and not finished: the process must not wait for it at exit."""
        return self._thread is not None and not self._done.is_set()

    def wait(self, timeout: float | None = None) -> bool:
        """Wait until loaded (or failed); Ctrl-C interrupts the wait, not the loading."""
        self.start()
        while not self._done.wait(0.05 if timeout is None else min(timeout, 0.05)):
            if timeout is not None:
                timeout -= 0.05
                if timeout <= 0:
                    return False
        return True
