"""Drawing a session's pictures: the map of every trial and the clearance plot.

Drawing dominates a chat turn, so on a machine with a spare core the map is
drawn in a second process while this one draws the clearance plot.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Sequence

from .environment import Environment
from .files import slug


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


def picture_paths(out: Path, env: Environment) -> dict[str, Path]:
    name = slug(env.name)
    return {"map": Path(out) / f"map-{name}.png", "clearance": Path(out) / f"clearance-{name}.png"}


def draw_trials(env: Environment, trials: Sequence, paths: dict[str, Path],
                worker: PictureWorker | None = None) -> dict[str, str]:
    """The map with every trial overlaid, and the clearance plot; returns the paths written."""
    from .render import plot_clearance, plot_map

    episodes = [t.episode for t in trials]
    map_labels = [t.label for t in trials]
    job = worker.submit(plot_map, env, episodes, paths["map"], map_labels) if worker else None
    plot_clearance(env, episodes, paths["clearance"], labels=[f"Trial {t.number}" for t in trials])
    drawn = False
    if job is not None:
        try:
            job.result(timeout=120)
            drawn = True
        except KeyboardInterrupt:
            raise
        except Exception:       # the worker failed or died: draw here from now on
            worker.close()
    if not drawn:
        plot_map(env, episodes, paths["map"], labels=map_labels)
    return {k: str(p) for k, p in paths.items()}
