"""Running a study: in this process, on a local Dask cluster, or on one started by hand.

Users are independent tasks (:func:`user_task`).  Small studies run in this
process; ``workers=N`` starts a ``LocalCluster`` of N processes with one thread
each on 127.0.0.1; ``scheduler="tcp://HOST:PORT"`` submits to a cluster started
with ``dask scheduler`` and ``dask worker``.  Each worker process loads the
sentence model once (:class:`ModelPlugin` at start-up, then a per-process
cache), never per task.  Results come back with ``as_completed`` and every
finished user is appended to ``users.jsonl`` in the study's folder and synced
to disk before the next one is taken (:class:`StudyStore`): an interrupted run,
or one whose worker died, loses nothing, and ``resume`` runs only the users
that are missing.  Results do not depend on where a user ran: each task
limits BLAS to one thread and starts every episode from fresh solvers.
"""

from __future__ import annotations

import json
import os
import threading
from pathlib import Path
from typing import Callable, Sequence

from .environment import Environment
from .files import write_atomic
from .parts import Parts
from .study import StudySettings, run_user


class StudyError(ValueError):
    """A study that cannot be run as asked; the message says why in one line."""


# ----------------------------------------------------------------------------- the store

class StudyStore:
    """A study's folder: ``settings.json`` (written first), ``users.jsonl`` (one finished
    user per line, appended and synced as they arrive) and ``runs.jsonl`` (how each
    invocation went: workers, seconds, users)."""

    def __init__(self, folder: Path):
        self.folder = Path(folder)
        self.settings_path = self.folder / "settings.json"
        self.users_path = self.folder / "users.jsonl"
        self.runs_path = self.folder / "runs.jsonl"

    def open(self, settings: dict, resume: bool) -> dict[int, dict]:
        """Start or continue the study; the users already finished, by index."""
        if self.folder.exists() and not self.folder.is_dir():
            raise StudyError(f"--out {self.folder}: exists and is not a folder")
        kept = self.users_path.exists() and self.users_path.stat().st_size > 0      # finished users
        if kept and not resume:
            raise StudyError(f"{self.folder} already holds a study: --resume continues it, or choose another --out")
        if resume and not self.settings_path.exists():
            raise StudyError(f"{self.folder} holds no study to resume (no {self.settings_path.name})")
        if not resume:      # no user finished (the scheduler was unreachable, say): nothing to lose, start afresh
            self.folder.mkdir(parents=True, exist_ok=True)
            write_atomic(self.settings_path, json.dumps(settings, indent=1) + "\n")
            return {}
        try:
            before = json.loads(self.settings_path.read_text(encoding="utf-8"))
        except (OSError, ValueError) as exc:
            raise StudyError(f"{self.settings_path}: cannot be read ({exc})") from None
        if before != settings:
            field = next((k for k in sorted(set(before) | set(settings)) if before.get(k) != settings.get(k)), "?")
            raise StudyError(f"{self.folder} holds a study with other settings (field '{field}': "
                             f"{json.dumps(before.get(field))} there, {json.dumps(settings.get(field))} here)")
        return self.finished()

    def finished(self) -> dict[int, dict]:
        """The users in ``users.jsonl``; a last line cut short by a kill is dropped from the file."""
        if not self.users_path.exists():
            return {}
        raw = self.users_path.read_bytes()
        done: dict[int, dict] = {}
        good = 0
        for line in raw.splitlines(keepends=True):
            if not line.endswith(b"\n"):
                break
            try:
                record = json.loads(line)
            except ValueError:
                break
            done[int(record["index"])] = record
            good += len(line)
        if good != len(raw):
            with open(self.users_path, "r+b") as f:
                f.truncate(good)
                os.fsync(f.fileno())
        return done

    def append(self, record: dict) -> None:
        line = json.dumps(record, ensure_ascii=False, separators=(",", ":")) + "\n"
        with open(self.users_path, "a", encoding="utf-8") as f:
            f.write(line)
            f.flush()
            os.fsync(f.fileno())

    def log_run(self, entry: dict) -> None:
        with open(self.runs_path, "a", encoding="utf-8") as f:
            f.write(json.dumps(entry) + "\n")


# ----------------------------------------------------------------------------- worker side

_LOCK = threading.Lock()
_INTERPRETERS: dict = {}           # model -> loaded Interpreter, one per process
_THREAD = threading.local()        # one Parts (controllers) per thread
MAX_CONTROLLERS = 12


def shared_interpreter(model: str | None, oracle: bool):
    """The process's interpreter (its model loaded once), or None for the oracle."""
    if oracle:
        return None
    with _LOCK:
        if model not in _INTERPRETERS:
            from .interpreter import Interpreter

            _INTERPRETERS[model] = Interpreter(("obstacle",), model=model).load()
        return _INTERPRETERS[model]


def worker_parts(settings: StudySettings) -> Parts:
    key = (settings.model, settings.oracle)
    parts = getattr(_THREAD, "parts", {})
    if key not in parts:
        parts[key] = Parts(interpreter=shared_interpreter(settings.model, settings.oracle),
                           max_controllers=MAX_CONTROLLERS)
        _THREAD.parts = parts
    return parts[key]


def user_task(settings: StudySettings, index: int, env: Environment) -> dict:
    """One user: what each Dask task (or the in-process loop) runs."""
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:  # pragma: no cover - comes with scikit-learn
        return run_user(settings, index, env, worker_parts(settings))
    with threadpool_limits(1):
        return run_user(settings, index, env, worker_parts(settings))


try:
    from distributed.diagnostics.plugin import WorkerPlugin as _WorkerPlugin
except ImportError:  # pragma: no cover - distributed is a dependency
    _WorkerPlugin = object


class ModelPlugin(_WorkerPlugin):
    """Loads the sentence model when a worker starts, before its first task."""

    name = "chatmpc-model"

    def __init__(self, model: str | None, oracle: bool):
        self.model, self.oracle = model, oracle

    def setup(self, worker=None):
        shared_interpreter(self.model, self.oracle)


# ----------------------------------------------------------------------------- client side

def environment_of(index: int, environments: Sequence[Environment]) -> Environment:
    """User i lives in environment i mod E."""
    return environments[index % len(environments)]


def execute(settings: StudySettings, environments: Sequence[Environment], todo: Sequence[int],
            on_done: Callable[[dict], None], on_failed: Callable[[int, BaseException], None],
            workers: int | None = None, scheduler: str | None = None,
            on_started: Callable[[str], None] | None = None) -> None:
    """Run the users ``todo``; ``on_done(record)`` is called for each as it finishes (in
    the order they finish), ``on_failed(index, error)`` for a user whose task raised.
    KeyboardInterrupt stops the run; the cluster this call started is shut down."""
    order = sorted(todo, key=lambda i: (i % len(environments), i))       # neighbours share a controller
    if not workers and not scheduler:
        if on_started is not None:
            on_started("in this process")
        for i in order:
            try:
                record = user_task(settings, i, environment_of(i, environments))
            except (KeyboardInterrupt, MemoryError):
                raise
            except Exception as exc:  # a failing user must not lose the others
                on_failed(i, exc)
                continue
            on_done(record)
        return
    _on_dask(settings, environments, order, on_done, on_failed, workers, scheduler, on_started)


def _on_dask(settings, environments, order, on_done, on_failed, workers, scheduler, on_started) -> None:
    import logging

    from distributed import Client, LocalCluster, as_completed

    cluster = client = None
    futures = []
    try:
        if workers:
            cluster = _local_cluster(LocalCluster, workers, logging.CRITICAL)
            client = Client(cluster)
        else:
            try:
                client = Client(scheduler, timeout=20)
            except (OSError, TimeoutError) as exc:
                raise StudyError(f"--scheduler {scheduler}: cannot connect ({exc})") from None
        if on_started is not None:
            n = len(client.scheduler_info(n_workers=-1).get("workers", {}))
            on_started(f"on {n} Dask worker{'s' if n != 1 else ''} ({client.scheduler.address})")
        client.register_plugin(ModelPlugin(settings.model, settings.oracle), name=ModelPlugin.name)
        index_of = {}
        for i in order:
            f = client.submit(user_task, settings, i, environment_of(i, environments), pure=False,
                              key=f"chatmpc-user-{i}-{os.getpid()}-{id(settings)}")
            futures.append(f)
            index_of[f.key] = i
        for future in as_completed(futures):
            try:
                record = future.result()
            except Exception as exc:
                on_failed(index_of[future.key], exc)
            else:
                on_done(record)
            future.release()
    finally:
        if client is not None:
            try:
                client.cancel([f for f in futures if not f.done()])
            except Exception:
                pass
            client.close()
        if cluster is not None:
            cluster.close()


def _local_cluster(LocalCluster, workers: int, log_level: int):
    """A LocalCluster whose worker processes ignore SIGINT: Ctrl-C at the terminal reaches the
    whole process group, and only this process should act on it (by shutting the cluster down).

    Its logs are kept below ``log_level``: a task's error reaches the client with its future,
    while a worker whose heartbeat finds the scheduler already gone (the usual race when a
    stopped study shuts its cluster down) would otherwise print a traceback.  No dashboard,
    and the scheduler's HTTP routes listen on a free port of 127.0.0.1, not on the fixed
    8787 that another study or program may hold (which printed a warning)."""
    import signal

    main = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN) if main else None
    try:
        return LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                            dashboard_address=None, silence_logs=log_level,
                            scheduler_kwargs={"dashboard_address": "127.0.0.1:0"})
    finally:
        if main:
            signal.signal(signal.SIGINT, previous)
