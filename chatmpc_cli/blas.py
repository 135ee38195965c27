"""One BLAS thread for the small matrix work of the control loop.

The controller's linear algebra (products of 16- to 64-wide matrices, the
small factorizations of Newton's method) is far too small to share among
threads: on a busy machine a step waits for BLAS threads to wake.  Measured on
clutter (2 cores at a load of about 6, wall clock, 8 episodes each, two runs):
J = 10, N = 32, step p90 4.8 ms against 16 ms with the default threads, median
0.5 against 1.2 to 3.0 ms; J = 2, N = 8, p90 5.5 to 7.9 against 12.3 to 12.7
ms; no clear difference at J = 5.  The limit applies while the returned
context is open and is restored after it.
"""

from __future__ import annotations

import contextlib

_CONTROLLER = None


def one_blas_thread():
    """A context in which numpy's and scipy's BLAS run on one thread (a no-op without threadpoolctl)."""
    global _CONTROLLER
    try:
        if _CONTROLLER is None:
            from threadpoolctl import ThreadpoolController

            _CONTROLLER = ThreadpoolController()
        return _CONTROLLER.limit(limits=1, user_api="blas")
    except Exception:  # pragma: no cover - threadpoolctl missing or unable to tell
        return contextlib.nullcontext()
